group_name: arm
start_state:
  joint_state:
    name: [a, b]
    position: [0.1, 0.2]
goal_constraints:
  - joint_constraints:
      - joint_name: a
        position: 1
        tolerance_above: 0.01
        tolerance_below: 0.01
