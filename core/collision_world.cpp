#include "collision_world.h"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <fcl/geometry/bvh/BVH_model.h>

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

double CollisionWorld::clearance(const State& s) const {
  const fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(&models_->robot, poseOf(s), &models_->environment, fcl::Transform3d::Identity(), request, result);
  return std::max(0.0, result.min_distance);
}

}  // namespace rsec
