#pragma once
// A robot of links and its environment of named objects as immutable FCL
// models (a link's or an object's meshes as one BVH, its primitives as
// FCL's shapes), shared by all threads, as CollisionWorld for a rigid body.
// A state is valid when it is within the joint limits, no link touches an
// object and no two links touch, except the pairs allowed (an SRDF's
// disable_collisions and a planning scene's allowed collision matrix, and
// always the links a joint joins).
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rsec/core/space/joint_space.h"
#include "rsec/core/world/mesh.h"
#include "rsec/core/robot/robot_model.h"

namespace rsec {

// One object of the environment, in the planning frame.
struct WorldObject {
  std::string name;
  TriangleMesh mesh;
  std::vector<Shape> shapes;

  bool hasGeometry() const { return !mesh.triangles.empty() || !shapes.empty(); }
  TriangleMesh displayMesh() const;  // the mesh and the shapes' tessellations, for drawing
};

// Which pairs are never checked: links by index (in any order), and
// (link, object) by index.
struct AllowedContacts {
  std::vector<std::pair<int, int>> links;
  std::vector<std::pair<int, int>> link_objects;
};

class RobotCollisionWorld {
 public:
  // An empty environment is allowed (self-collision only).
  RobotCollisionWorld(RobotModel robot, std::vector<WorldObject> environment, AllowedContacts allowed);
  // One object, "world" (a .cfg's world mesh), and disabled link pairs.
  RobotCollisionWorld(RobotModel robot, const TriangleMesh& environment, std::vector<std::pair<int, int>> disabled);
  ~RobotCollisionWorld();
  RobotCollisionWorld(const RobotCollisionWorld&) = delete;
  RobotCollisionWorld& operator=(const RobotCollisionWorld&) = delete;

  const RobotModel& robot() const { return robot_; }
  const JointSpace& limits() const { return limits_; }
  const std::vector<WorldObject>& objects() const { return objects_; }
  // The link pairs checked against each other (smaller index first), and
  // the (link, object) pairs checked.
  const std::vector<std::pair<int, int>>& selfPairs() const { return self_pairs_; }
  const std::vector<std::pair<int, int>>& objectPairs() const { return object_pairs_; }

  // Within the limits, and no contact. Thread-safe.
  bool isValid(const JointState& q) const;
  // Why q is not valid: the first joint beyond its limits ("panda_joint4 =
  // 0.1 beyond [-3.0718, -0.0698]") or the first pair in contact
  // ("panda_hand - shelf_top", "panda_hand - panda_link2"); empty when it is.
  std::string whyInvalid(const JointState& q) const;
  // How far every link point may move before a contact is possible: the
  // smallest distance of a moving link to the environment and of a checked
  // pair (halved when both of its links move). Links that no joint moves
  // keep their distances. 0 in contact; infinite when nothing can meet.
  // Thread-safe.
  double clearance(const JointState& q) const { return clearanceLowerBound(q, 0.0); }
  // A lower bound on clearance(q) within a factor 1 + rel_err of it, and at
  // most `enough` (as CollisionWorld's). Thread-safe.
  double clearanceLowerBound(const JointState& q, double rel_err,
                             double enough = std::numeric_limits<double>::infinity()) const;
  // At least the largest distance any link point travels along the
  // interpolated motion from a to b (RobotModel::displacementBound).
  double displacementBound(const JointState& a, const JointState& b) const {
    return robot_.displacementBound(limits_, a, b);
  }
  // Interpolation has no lag in joint space (see CollisionWorld's).
  static double rotationLag(const JointState&, const JointState&) { return 0.0; }

 private:
  struct Models;
  // The first pair in contact at these link poses, as (link, link) or
  // (link, -1 - object); nothing when none is.
  std::optional<std::pair<int, int>> firstContact(const std::vector<Eigen::Isometry3d>& poses) const;
  RobotModel robot_;
  JointSpace limits_;
  std::vector<WorldObject> objects_;
  std::unique_ptr<const Models> models_;
  std::vector<std::pair<int, int>> self_pairs_, object_pairs_;
};

}  // namespace rsec
