#include "rsec/core/collision_world.h"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/narrowphase/detail/traversal/collision_node.h>
#include <fcl/narrowphase/detail/traversal/distance/mesh_distance_traversal_node.h>

#include <limits>
#include <stdexcept>

namespace rsec {

using Model = fcl::BVHModel<fcl::OBBRSSd>;

struct CollisionWorld::Models {
  Model robot;
  Model environment;
};

namespace {

void build(Model& model, const TriangleMesh& mesh, const char* what) {
  if (mesh.triangles.empty()) throw std::invalid_argument(std::string(what) + " mesh has no triangles");
  std::vector<fcl::Triangle> tris;
  tris.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) tris.emplace_back(t[0], t[1], t[2]);
  model.beginModel();
  model.addSubModel(mesh.vertices, tris);
  model.endModel();
}

fcl::Transform3d poseOf(const State& s) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = s.q.normalized().toRotationMatrix();
  tf.translation() = s.t;
  return tf;
}

}  // namespace

CollisionWorld::CollisionWorld(const TriangleMesh& robot, const TriangleMesh& environment, Bounds bounds)
    : bounds_(bounds), robot_triangles_(robot.triangles.size()), environment_triangles_(environment.triangles.size()) {
  auto models = std::make_unique<Models>();
  build(models->robot, robot, "robot");
  build(models->environment, environment, "environment");
  models_ = std::move(models);
  for (const auto& v : robot.vertices) robot_radius_ = std::max(robot_radius_, v.norm());
}

CollisionWorld::~CollisionWorld() = default;

bool CollisionWorld::isValid(const State& s) const {
  if (!bounds_.contains(s.t)) return false;
  const fcl::CollisionRequestd request;  // first contact is enough
  fcl::CollisionResultd result;
  fcl::collide(&models_->robot, poseOf(s), &models_->environment, fcl::Transform3d::Identity(), request, result);
  return !result.isCollision();
}

double CollisionWorld::clearance(const State& s) const { return clearanceLowerBound(s, 0.0); }

double CollisionWorld::clearanceLowerBound(const State& s, double rel_err) const {
  // fcl::distance copies the request into its traversal node but not the
  // node's own rel_err/abs_err (FCL 0.7, setupMeshDistanceOrientedNode), so the
  // node is driven here. It prunes a pair of volumes at distance c once
  // c >= best - abs_err and c * (1 + rel_err) >= best: with an unbounded
  // abs_err every pruned pair is at least best / (1 + rel_err) away.
  const fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::detail::MeshDistanceTraversalNodeOBBRSS<double> node;
  fcl::detail::initialize(node, models_->robot, poseOf(s), models_->environment, fcl::Transform3d::Identity(),
                          request, result);
  node.rel_err = rel_err;
  node.abs_err = rel_err > 0 ? std::numeric_limits<double>::infinity() : 0.0;
  fcl::detail::distance(&node);
  return std::max(0.0, result.min_distance) / (1.0 + rel_err);
}

}  // namespace rsec
