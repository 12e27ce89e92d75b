start_state: {joint_state: {name: [a, b], position: [1]}}
goal_constraints: [{joint_constraints: [{joint_name: a, position: 0}]}]
