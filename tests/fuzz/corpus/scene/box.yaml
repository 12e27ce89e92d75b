world:
  collision_objects:
    - header:
        frame_id: base_link
      id: side_cap
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [0.9, 0, 1.35]
          orientation: [0, 0.383, 0, 0.924]
