#include "rsec/core/world/collision_world.h"

#include <stdexcept>

#include "rsec/core/world/detail/fcl_models.h"

namespace rsec {

using Model = detail::BvhModel;

struct CollisionWorld::Models {
  Model robot;
  Model environment;
};

namespace {

void build(Model& model, const TriangleMesh& mesh, const char* what) {
  if (mesh.triangles.empty()) throw std::invalid_argument(std::string(what) + " mesh has no triangles");
  detail::buildBvh(model, mesh);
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
  return bounds_.contains(s.t) &&
         !detail::inContact(models_->robot, poseOf(s), models_->environment, fcl::Transform3d::Identity());
}

std::string CollisionWorld::whyInvalid(const State& s) const {
  if (!bounds_.contains(s.t)) return "out of bounds";
  return isValid(s) ? "" : "robot - world";
}

double CollisionWorld::clearance(const State& s) const { return clearanceLowerBound(s, 0.0); }

double CollisionWorld::clearanceLowerBound(const State& s, double rel_err, double enough) const {
  return detail::distanceLowerBound(models_->robot, poseOf(s), models_->environment, fcl::Transform3d::Identity(),
                                    rel_err, enough);
}

}  // namespace rsec
