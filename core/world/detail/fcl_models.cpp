#include "rsec/core/world/detail/fcl_models.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <limits>

namespace rsec::detail {

void buildBvh(BvhModel& model, const TriangleMesh& mesh) {
  std::vector<fcl::Triangle> tris;
  tris.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) tris.emplace_back(t[0], t[1], t[2]);
  model.beginModel();
  model.addSubModel(mesh.vertices, tris);
  model.endModel();
}

namespace {

// Bounds this far apart are apart for FCL too: its GJK tolerance is 1e-6.
constexpr double kApartMargin = 1e-4;

bool collide(const fcl::CollisionGeometryd& a, const fcl::Transform3d& pose_a, const fcl::CollisionGeometryd& b,
             const fcl::Transform3d& pose_b) {
  const fcl::CollisionRequestd request;  // first contact is enough
  fcl::CollisionResultd result;
  fcl::collide(&a, pose_a, &b, pose_b, request, result);
  return result.isCollision();
}

// FCL's own distance, for pairs with a shape: no walk of ours for them. In
// contact FCL 0.7 leaves a shape-triangle distance unset (sphereTriangleDistance
// returns false), so contact is asked first.
double distance(const fcl::CollisionGeometryd& a, const fcl::Transform3d& pose_a, const fcl::CollisionGeometryd& b,
                const fcl::Transform3d& pose_b, double rel_err) {
  if (collide(a, pose_a, b, pose_b)) return 0.0;
  fcl::DistanceRequestd request;
  request.rel_err = rel_err;
  fcl::DistanceResultd result;
  fcl::distance(&a, pose_a, &b, pose_b, request, result);
  return std::max(0.0, result.min_distance) / (1.0 + rel_err);
}

std::shared_ptr<const fcl::CollisionGeometryd> fclShape(const Shape& s) {
  switch (s.kind) {
    case Shape::Kind::kBox: return std::make_shared<fcl::Boxd>(s.size);
    case Shape::Kind::kSphere: return std::make_shared<fcl::Sphered>(s.size.x());
    case Shape::Kind::kCylinder: return std::make_shared<fcl::Cylinderd>(s.size.x(), s.size.y());
    case Shape::Kind::kCone: return std::make_shared<fcl::Coned>(s.size.x(), s.size.y());
  }
  return nullptr;
}

}  // namespace

// A shape's tessellation encloses it, so its points bound the shape too.
Geometry::Geometry(const TriangleMesh& mesh, const std::vector<Shape>& shapes) {
  std::vector<Eigen::Vector3d> points;
  if (!mesh.triangles.empty()) {
    buildBvh(mesh_.emplace(), mesh);
    points = mesh.vertices;
  }
  for (const Shape& s : shapes) {
    shapes_.push_back({fclShape(s), s.pose});
    const auto enclosing = s.tessellated().vertices;
    points.insert(points.end(), enclosing.begin(), enclosing.end());
  }
  for (const auto& p : points) box_.extend(p);
  ball_centre_ = box_.isEmpty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(box_.center());
  for (const auto& p : points) ball_radius_ = std::max(ball_radius_, (p - ball_centre_).norm());
}

// The smaller ball against the other's box: one transform, and where one
// body is much the smaller (a link before a shelf), much the tighter bound.
double boundsApart(const Geometry& a, const fcl::Transform3d& pose_a, const Geometry& b, const fcl::Transform3d& pose_b) {
  if (b.ball_radius_ < a.ball_radius_) return boundsApart(b, pose_b, a, pose_a);
  const Eigen::Vector3d centre = pose_b.inverse(Eigen::Isometry) * (pose_a * a.ball_centre_);
  return b.box_.exteriorDistance(centre) - a.ball_radius_;
}

bool inContact(const Geometry& a, const fcl::Transform3d& pose_a, const Geometry& b, const fcl::Transform3d& pose_b) {
  if (boundsApart(a, pose_a, b, pose_b) > kApartMargin) return false;
  if (a.mesh_ && b.mesh_ && inContact(*a.mesh_, pose_a, *b.mesh_, pose_b)) return true;
  for (const auto& s : a.shapes_) {
    const fcl::Transform3d at = pose_a * s.pose;
    if (b.mesh_ && collide(*s.geometry, at, *b.mesh_, pose_b)) return true;
    for (const auto& t : b.shapes_)
      if (collide(*s.geometry, at, *t.geometry, pose_b * t.pose)) return true;
  }
  for (const auto& t : b.shapes_)
    if (a.mesh_ && collide(*a.mesh_, pose_a, *t.geometry, pose_b * t.pose)) return true;
  return false;
}

double distanceLowerBound(const Geometry& a, const fcl::Transform3d& pose_a, const Geometry& b,
                          const fcl::Transform3d& pose_b, double rel_err, double enough) {
  // Where FCL could only confirm `enough`: the traversal below then returns it too.
  if (boundsApart(a, pose_a, b, pose_b) > enough * (1.0 + rel_err) + kApartMargin) return enough;
  double d = enough;
  if (a.mesh_ && b.mesh_) d = distanceLowerBound(*a.mesh_, pose_a, *b.mesh_, pose_b, rel_err, d);
  for (const auto& s : a.shapes_) {
    const fcl::Transform3d at = pose_a * s.pose;
    if (b.mesh_) d = std::min(d, distance(*s.geometry, at, *b.mesh_, pose_b, rel_err));
    for (const auto& t : b.shapes_) d = std::min(d, distance(*s.geometry, at, *t.geometry, pose_b * t.pose, rel_err));
  }
  for (const auto& t : b.shapes_)
    if (a.mesh_) d = std::min(d, distance(*a.mesh_, pose_a, *t.geometry, pose_b * t.pose, rel_err));
  return d;
}

}  // namespace rsec::detail
