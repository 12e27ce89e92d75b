name: cell
world:
  collision_objects:
    - id: table
      header: {frame_id: panda_link0}
      primitives:
        - type: box
          dimensions: [0.4, 0.4, 0.1]
      primitive_poses:
        - position: [0, 0, 0.05]
          orientation: [0, 0, 0, 1]
    - id: ball
      primitives: [{type: 2, dimensions: [0.05]}]
      primitive_poses: [{position: {x: 0.6, y: 0.4, z: 0.5}, orientation: {x: 0, y: 0, z: 0, w: 1}}]
    - id: can
      pose: {position: [0.6, -0.4, 0.2], orientation: [0, 0, 0.7071068, 0.7071068]}
      primitives: [{type: cylinder, dimensions: [0.3, 0.05]}, {type: CONE, dimensions: [0.2, 0.04]}]
      primitive_poses:
        - {position: [0, 0, 0], orientation: [0, 0, 0, 1]}
        - {position: [0.1, 0, 0], orientation: [0, 0.3826834, 0, 0.9238795]}
    - id: plate
      meshes:
        - vertices: [[0.7, 0, 0.9], {x: 0.8, y: 0, z: 0.9}, [0.7, 0.1, 0.9]]
          triangles: [{vertex_indices: [0, 1, 2]}]
      mesh_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]
robot_state:
  joint_state:
    name: [panda_joint7, panda_joint6]
    position: [0.5, 1.2]
allowed_collision_matrix:
  entry_names: [panda_link0, table, nothing]
  entry_values:
    - enabled: [false, true, false]
    - enabled: [true, false, false]
    - enabled: [false, false, false]
