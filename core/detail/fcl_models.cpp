#include "rsec/core/detail/fcl_models.h"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/detail/traversal/collision_node.h>
#include <fcl/narrowphase/detail/traversal/distance/mesh_distance_traversal_node.h>
#include <fcl/narrowphase/distance.h>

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

bool inContact(const BvhModel& a, const fcl::Transform3d& pose_a, const BvhModel& b, const fcl::Transform3d& pose_b) {
  const fcl::CollisionRequestd request;  // first contact is enough
  fcl::CollisionResultd result;
  fcl::collide(&a, pose_a, &b, pose_b, request, result);
  return result.isCollision();
}

double distanceLowerBound(const BvhModel& a, const fcl::Transform3d& pose_a, const BvhModel& b,
                          const fcl::Transform3d& pose_b, double rel_err) {
  // fcl::distance copies the request into its traversal node but not the
  // node's own rel_err/abs_err (FCL 0.7, setupMeshDistanceOrientedNode), so the
  // node is driven here. It prunes a pair of volumes at distance c once
  // c >= best - abs_err and c * (1 + rel_err) >= best: with an unbounded
  // abs_err every pruned pair is at least best / (1 + rel_err) away.
  const fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::detail::MeshDistanceTraversalNodeOBBRSS<double> node;
  fcl::detail::initialize(node, a, pose_a, b, pose_b, request, result);
  node.rel_err = rel_err;
  node.abs_err = rel_err > 0 ? std::numeric_limits<double>::infinity() : 0.0;
  fcl::detail::distance(&node);
  return std::max(0.0, result.min_distance) / (1.0 + rel_err);
}

}  // namespace rsec::detail
