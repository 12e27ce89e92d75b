#pragma once
// A MoveIt work cell for the Panda as text: a planning scene, a motion plan
// request and an SRDF with groups (tests/io/moveit_yaml_test.cpp reads them
// field by field, tests/apps/bench_test.cpp benches them).
namespace rsec::test {

// A table around the Panda's base, a sphere, a cylinder and a cone beside it
// (one turned), and an inline mesh; the ACM allows the base on the table.
inline constexpr const char* kScene = R"(name: cell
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
)";

// Joints given out of order, with fingers the group does not move; joint 4's
// goal lies just below its limit, within its tolerance.
inline constexpr const char* kRequest = R"(group_name: panda_arm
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
)";

// The Panda's arm as a chain to link5: joints 6 and 7 are held.
inline constexpr const char* kSrdf = R"(<robot name="panda">
  <group name="panda_arm"><chain base_link="panda_link0" tip_link="panda_link5"/></group>
  <group name="wrist"><joint name="panda_joint6"/><link name="panda_link7"/></group>
  <group name="both"><group name="wrist"/><joint name="panda_joint1"/></group>
</robot>)";

}  // namespace rsec::test
