#pragma once
// FCL's models of what collides: a triangle mesh as a BVH, primitives as
// FCL's own shapes, and the contact and distance tests between two placed
// geometries: what the rigid-body and the robot collision worlds share.
#include <fcl/geometry/bvh/BVH_model.h>

#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "rsec/core/world/mesh.h"
#include "rsec/core/world/shape.h"

namespace rsec::detail {

using BvhModel = fcl::BVHModel<fcl::OBBRSSd>;

// The mesh must have triangles.
void buildBvh(BvhModel& model, const TriangleMesh& mesh);

bool inContact(const BvhModel& a, const fcl::Transform3d& pose_a, const BvhModel& b, const fcl::Transform3d& pose_b);

// A lower bound on the distance within a factor 1 + rel_err of it (0 in
// contact); rel_err = 0 gives the distance. Nothing beyond `enough` is
// proved: the result is at most `enough`, and volumes that far apart are
// never opened, so a query whose answer only matters up to a point is cheap
// where the bodies are farther apart than that.
double distanceLowerBound(const BvhModel& a, const fcl::Transform3d& pose_a, const BvhModel& b,
                          const fcl::Transform3d& pose_b, double rel_err,
                          double enough = std::numeric_limits<double>::infinity());

// A mesh and primitives in one frame, as one body; immutable once built.
// Its ball and box (in its own frame) answer most pairs of a robot's links
// and a cell's objects before FCL is asked: such pairs are far apart.
class Geometry {
 public:
  Geometry(const TriangleMesh& mesh, const std::vector<Shape>& shapes);
  bool empty() const { return !mesh_ && shapes_.empty(); }
  // Whether any part of a placed at pose_a touches any part of b at pose_b.
  friend bool inContact(const Geometry& a, const fcl::Transform3d& pose_a, const Geometry& b,
                        const fcl::Transform3d& pose_b);
  // The smallest distance between their parts, as distanceLowerBound of two
  // meshes (a shape's distance is FCL's GJK distance, exact to its tolerance,
  // and asked whole: `enough` bounds only the result and the mesh pair).
  friend double distanceLowerBound(const Geometry& a, const fcl::Transform3d& pose_a, const Geometry& b,
                                   const fcl::Transform3d& pose_b, double rel_err, double enough);
  // A lower bound on that distance from the balls and boxes alone (the
  // smaller ball against the other's box); at most 0 where they overlap.
  friend double boundsApart(const Geometry& a, const fcl::Transform3d& pose_a, const Geometry& b,
                            const fcl::Transform3d& pose_b);

 private:
  struct Part {
    std::shared_ptr<const fcl::CollisionGeometryd> geometry;
    fcl::Transform3d pose;
  };
  std::optional<BvhModel> mesh_;
  std::vector<Part> shapes_;
  Eigen::AlignedBox3d box_;        // every part's points
  Eigen::Vector3d ball_centre_;    // the box's centre
  double ball_radius_ = 0;         // its farthest point from it
};

bool inContact(const Geometry& a, const fcl::Transform3d& pose_a, const Geometry& b, const fcl::Transform3d& pose_b);
double distanceLowerBound(const Geometry& a, const fcl::Transform3d& pose_a, const Geometry& b,
                          const fcl::Transform3d& pose_b, double rel_err,
                          double enough = std::numeric_limits<double>::infinity());
double boundsApart(const Geometry& a, const fcl::Transform3d& pose_a, const Geometry& b,
                   const fcl::Transform3d& pose_b);

}  // namespace rsec::detail
