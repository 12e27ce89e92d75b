group_name: panda_arm
allowed_planning_time: 5
start_state:
  joint_state:
    name: [panda_finger_joint1, panda_joint5, panda_joint4, panda_joint3, panda_joint2, panda_joint1, panda_joint6, panda_joint7]
    position: [0.03, 0, -2.356, 0, -0.785, 0, 1.571, 0.785]
goal_constraints:
  - joint_constraints:
      - {joint_name: panda_joint1, position: 1.0, tolerance_above: 0.01, tolerance_below: 0.01}
      - {joint_name: panda_joint2, position: 0.2}
      - {joint_name: panda_joint3, position: 0.0}
      - {joint_name: panda_joint4, position: -3.08, tolerance_above: 0.02, tolerance_below: 0.02}
      - {joint_name: panda_joint5, position: 0.1}
