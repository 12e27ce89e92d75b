name: nothing
world: {collision_objects: []}
