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
      primitives: [{type