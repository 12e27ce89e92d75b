start_state: {joint_state: {name: [a], position: [1]}}
goal_constraints: []
