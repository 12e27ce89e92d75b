#pragma once
// A robot as a tree of rigid links joined by joints, URDF's model: each
// joint places its child link's frame at parent-frame * origin * motion(q),
// the motion a rotation about (revolute, continuous) or a translation along
// (prismatic) the joint's unit axis. A mimic joint follows its leader
// (q = multiplier * q_leader + offset) and is not a coordinate of a state.
// Forward kinematics is written here
// rather than taken from KDL: it is a product of transforms along the tree,
// and collision checking wants every link's pose at once, which is what
// linkPoses gives in one pass.
#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

#include "rsec/core/space/joint_space.h"
#include "rsec/core/world/mesh.h"
#include "rsec/core/world/shape.h"

namespace rsec {

struct RobotLink {
  std::string name;
  TriangleMesh collision;     // in the link's frame; empty for a link without meshes
  std::vector<Shape> shapes;  // primitives, in the link's frame

  bool hasGeometry() const { return !collision.triangles.empty() || !shapes.empty(); }
  // The meshes and the shapes' tessellations, for drawing.
  TriangleMesh displayMesh() const;
};

enum class JointType { kRevolute, kContinuous, kPrismatic, kFixed };

struct RobotJoint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent = -1;  // link indices
  int child = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double lower = 0;  // limits of revolute and prismatic joints
  double upper = 0;
  std::string mimic;  // the leader's name, for a mimic joint
  double multiplier = 1;
  double offset = 0;
};

class RobotModel {
 public:
  // Throws std::invalid_argument unless the joints form one tree over the
  // links (every link but the root is the child of exactly one joint) and
  // every mimic joint follows a moving joint, without a cycle.
  RobotModel(std::string name, std::vector<RobotLink> links, std::vector<RobotJoint> joints);

  const std::string& name() const { return name_; }
  const std::vector<RobotLink>& links() const { return links_; }
  // Ordered so that a joint comes after the joint that places its parent.
  const std::vector<RobotJoint>& joints() const { return joints_; }
  int root() const { return root_; }
  int linkIndex(const std::string& name) const;  // -1 if absent
  // The joints a state sets (moving and not mimic), in the order of a
  // JointState's coordinates.
  const std::vector<int>& activeJoints() const { return active_; }
  std::vector<JointLimits> jointLimits() const;

  // Every link's pose in the root link's frame.
  std::vector<Eigen::Isometry3d> linkPoses(const JointState& q) const;

  // For each active joint, the farthest any point of the links it moves can
  // lie from its axis in any configuration (1 for a prismatic joint: its
  // points move as far as it does), plus |multiplier| times that of each
  // joint that mimics it.
  const std::vector<double>& jointReach() const { return reach_; }
  // At least the largest distance any link point travels along the
  // interpolated motion from a to b: sum_i reach_i |dq_i|.
  double displacementBound(const JointSpace& space, const JointState& a, const JointState& b) const;

  // Whether a moving joint lies between the root and the link.
  bool linkMoves(int link) const { return link_moves_[link]; }
  // Pairs of links joined by a joint, or by a chain of joints through links
  // without geometry (as MoveIt's "Adjacent"); smaller index first.
  std::vector<std::pair<int, int>> adjacentLinks() const;

  // The robot of a planning group: every active joint outside `group` (by
  // name) held at its value in `values`, else at 0 within its limits, as a
  // fixed joint whose origin takes the motion; a mimic joint of a held one
  // is held where it follows it to. The links stay as they are. Throws
  // std::invalid_argument naming a group joint the robot has no active
  // joint of.
  RobotModel heldExcept(const std::vector<std::string>& group, const std::vector<std::pair<std::string, double>>& values) const;
  // The value a held joint takes by default: 0, within its limits.
  static double defaultPosition(const RobotJoint& j);

 private:
  void orderJoints();
  void resolveMimics();
  double subtreeReach(int link) const;
  double jointReach(int joint) const;
  double slideReach(std::size_t joint) const;

  std::string name_;
  std::vector<RobotLink> links_;
  std::vector<RobotJoint> joints_;
  std::vector<int> active_;
  struct Follow {
    int leader = -1;  // the active joint a mimic joint follows
    double multiplier = 1, offset = 0;
  };
  std::vector<Follow> follow_;  // per joint
  std::vector<double> reach_;
  std::vector<bool> link_moves_;
  int root_ = -1;
};

}  // namespace rsec
