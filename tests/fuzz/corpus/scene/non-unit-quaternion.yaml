world: {collision_objects: [{id: o, primitives: [{type: box, dimensions: [1, 1, 1]}], primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 2]}]}]}
