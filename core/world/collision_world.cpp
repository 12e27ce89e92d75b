#include "rsec/core/world/collision_world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "rsec/core/world/detail/distance_grid.h"
#include "rsec/core/world/detail/fcl_models.h"

namespace rsec {

using Model = detail::BvhModel;

namespace {

// The grid before FCL, in robot radii (R): balls of a 0.3 R cell hold the
// robot, the grid's points lie half a cell apart (a lookup errs by at most
// their diagonal, 0.26 R) and keep distances up to 3 R. Chosen by a sweep
// on one roadmap (results/throughput/README.md): finer or coarser did no
// better. At most kGridPoints points: a larger world gets a coarser grid.
constexpr double kBallCell = 0.3;
constexpr double kGridSpacing = 0.5 * kBallCell;
constexpr double kGridReach = 3;
constexpr double kGridPoints = 1 << 25;
// Bodies this far apart are apart for FCL's triangle test too.
constexpr double kGridMargin = 1e-4;

}  // namespace

struct CollisionWorld::Models {
  Model robot;
  Model environment;
  // Before FCL: a lower bound on the clearance at `pose` from the grid,
  // found only as far as `needed` (it stops once a ball comes that close).
  std::vector<detail::Ball> balls;  // hold the robot's triangles
  double whole = 0;                 // the ball around the robot's origin that holds them all
  std::unique_ptr<detail::DistanceGrid> grid;
  void addGrid(const TriangleMesh& robot, const TriangleMesh& environment, const Bounds& bounds, double robot_radius);
  double gridClearance(const fcl::Transform3d& pose, double needed) const;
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
  for (const auto& v : robot.vertices) robot_radius_ = std::max(robot_radius_, v.norm());
  models->addGrid(robot, environment, bounds_, robot_radius_);
  models_ = std::move(models);
}

// The grid covers every ball centre of a robot in bounds. A robot of one
// point has no balls, and unbounded bounds no grid: FCL alone answers there.
void CollisionWorld::Models::addGrid(const TriangleMesh& robot, const TriangleMesh& environment, const Bounds& bounds,
                                     double robot_radius) {
  Eigen::AlignedBox3d region(bounds.min, bounds.max);
  if (!(robot_radius > 0) || !std::isfinite(region.volume())) return;
  const double spacing = std::max(kGridSpacing * robot_radius, std::cbrt(region.volume() / kGridPoints));
  region.min().array() -= robot_radius + spacing;
  region.max().array() += robot_radius + spacing;
  whole = robot_radius;
  balls = detail::coveringBalls(robot, kBallCell * robot_radius);
  grid = std::make_unique<detail::DistanceGrid>(environment, region, spacing, kGridReach * robot_radius);
}

// The robot's whole ball, then each of its balls until one comes within `needed`.
double CollisionWorld::Models::gridClearance(const fcl::Transform3d& pose, double needed) const {
  if (!grid) return -std::numeric_limits<double>::infinity();
  const double first = grid->lowerBound(pose.translation()) - whole;
  if (first > needed) return first;
  double least = std::numeric_limits<double>::infinity();
  for (const auto& b : balls) {
    least = std::min(least, grid->lowerBound(pose * b.centre) - b.radius);
    if (least <= needed) break;
  }
  return least;
}

CollisionWorld::~CollisionWorld() = default;

bool CollisionWorld::isValid(const State& s) const {
  if (!bounds_.contains(s.t)) return false;
  const fcl::Transform3d pose = poseOf(s);
  return models_->gridClearance(pose, kGridMargin) > kGridMargin ||
         !detail::inContact(models_->robot, pose, models_->environment, fcl::Transform3d::Identity());
}

std::string CollisionWorld::whyInvalid(const State& s) const {
  if (!bounds_.contains(s.t)) return "out of bounds";
  return isValid(s) ? "" : "robot - world";
}

double CollisionWorld::clearance(const State& s) const { return clearanceLowerBound(s, 0.0); }

double CollisionWorld::clearanceLowerBound(const State& s, double rel_err, double enough) const {
  const fcl::Transform3d pose = poseOf(s);
  // An exact clearance (enough infinite) is beyond what a grid can show.
  if (std::isfinite(enough) && models_->gridClearance(pose, enough + kGridMargin) > enough + kGridMargin) return enough;
  return detail::distanceLowerBound(models_->robot, pose, models_->environment, fcl::Transform3d::Identity(),
                                    rel_err, enough);
}

}  // namespace rsec
