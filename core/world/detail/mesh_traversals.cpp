// FCL's mesh-mesh traversals walked without their nodes' virtual calls (the
// BvhModel overloads of fcl_models.h). Sanitizer builds compile this file as
// libfcl is compiled, optimised and uninstrumented (core/CMakeLists.txt).
#include "rsec/core/world/detail/fcl_models.h"

#include <fcl/narrowphase/detail/primitive_shape_algorithm/triangle_distance.h>
#include <fcl/narrowphase/detail/traversal/collision/intersect.h>

#include <algorithm>
#include <limits>

namespace rsec::detail {

namespace {

// FCL's mesh-mesh contact test (fcl::collide of two OBBRSS models: its
// collisionRecurse over a MeshCollisionTraversalNodeOBBRSS, first contact
// only) without the traversal node's virtual calls, about 30 % of its time
// on a free state (results/throughput/README.md): the same OBB tests in the
// same order, the same descent rule and the same triangle test, so the same
// answer to the bit.
class MeshContact {
 public:
  MeshContact(const BvhModel& a, const fcl::Transform3d& pose_a, const BvhModel& b, const fcl::Transform3d& pose_b)
      : a_(a), b_(b) {
    fcl::relativeTransform(pose_a.linear(), pose_a.translation(), pose_b.linear(), pose_b.translation(), R_, T_);
  }

  bool found() const { return recurse(0, 0); }

 private:
  bool recurse(int i, int j) const {
    const auto &m = a_.getBV(i), &n = b_.getBV(j);
    if (!fcl::overlap(R_, T_, m.bv, n.bv)) return false;
    if (m.isLeaf() && n.isLeaf()) return trianglesMeet(m.primitiveId(), n.primitiveId());
    if (n.isLeaf() || (!m.isLeaf() && m.bv.size() > n.bv.size()))
      return recurse(m.leftChild(), j) || recurse(m.rightChild(), j);
    return recurse(i, n.leftChild()) || recurse(i, n.rightChild());
  }

  bool trianglesMeet(int s, int t) const {
    const fcl::Triangle &p = a_.tri_indices[s], &q = b_.tri_indices[t];
    const auto *u = a_.vertices, *v = b_.vertices;
    return fcl::detail::Intersect<double>::intersect_Triangle(u[p[0]], u[p[1]], u[p[2]], v[q[0]], v[q[1]], v[q[2]],
                                                              R_, T_);
  }

  const BvhModel &a_, &b_;
  fcl::Matrix3d R_;  // b's frame in a's, as FCL's oriented nodes keep it
  fcl::Vector3d T_;
};

// FCL's mesh-mesh distance (fcl::detail::distance over a
// MeshDistanceTraversalNodeOBBRSS, its recursion of a queue of 2) without the
// node's virtual calls: the same RSS bounds, the same order and pruning, the
// same triangle distances, so the same answer to the bit. It prunes a pair of
// volumes at distance c once c >= best - abs_err and c·(1 + rel_err) >= best;
// with an unbounded abs_err (rel_err > 0) every pruned pair is at least
// best / (1 + rel_err) away. A `best` started at enough·(1 + rel_err) prunes
// the far pairs from the first test on, and the bound stays sound: it is only
// a best not yet found. (fcl::distance would not do: it leaves the node's own
// rel_err and abs_err at 0, FCL 0.7.)
class MeshDistance {
 public:
  MeshDistance(const BvhModel& a, const fcl::Transform3d& pose_a, const BvhModel& b, const fcl::Transform3d& pose_b,
               double rel_err, double best)
      : a_(a),
        b_(b),
        tf_(pose_a.inverse(Eigen::Isometry) * pose_b),
        rel_err_(rel_err),
        abs_err_(rel_err > 0 ? std::numeric_limits<double>::infinity() : 0.0),
        best_(best) {}

  // FCL starts from the first triangles' distance.
  double found() {
    triangles(0, 0);
    recurse(0, 0);
    return best_;
  }

 private:
  void recurse(int i, int j) {
    const auto &m = a_.getBV(i), &n = b_.getBV(j);
    if (m.isLeaf() && n.isLeaf()) return triangles(m.primitiveId(), n.primitiveId());
    int i1 = i, j1 = j, i2 = i, j2 = j;
    if (n.isLeaf() || (!m.isLeaf() && m.bv.size() > n.bv.size()))
      i1 = m.leftChild(), i2 = m.rightChild();
    else
      j1 = n.leftChild(), j2 = n.rightChild();
    const double d1 = bound(i1, j1), d2 = bound(i2, j2);
    if (d2 < d1) std::swap(i1, i2), std::swap(j1, j2);  // the nearer pair first, as FCL
    if (!canStop(std::min(d1, d2))) recurse(i1, j1);
    if (!canStop(std::max(d1, d2))) recurse(i2, j2);
  }

  bool canStop(double c) const { return c >= best_ - abs_err_ && c * (1 + rel_err_) >= best_; }

  double bound(int i, int j) const {
    return fcl::distance(tf_.linear(), tf_.translation(), a_.getBV(i).bv, b_.getBV(j).bv);
  }

  void triangles(int s, int t) {
    const fcl::Triangle &p = a_.tri_indices[s], &q = b_.tri_indices[t];
    const auto *u = a_.vertices, *v = b_.vertices;
    fcl::Vector3d on_a, on_b;
    best_ = std::min(best_, fcl::detail::TriangleDistance<double>::triDistance(u[p[0]], u[p[1]], u[p[2]], v[q[0]],
                                                                               v[q[1]], v[q[2]], tf_, on_a, on_b));
  }

  const BvhModel &a_, &b_;
  const fcl::Transform3d tf_;  // b's frame in a's, as FCL's oriented node keeps it
  const double rel_err_, abs_err_;
  double best_;
};

}  // namespace

bool inContact(const BvhModel& a, const fcl::Transform3d& pose_a, const BvhModel& b, const fcl::Transform3d& pose_b) {
  return MeshContact(a, pose_a, b, pose_b).found();
}

double distanceLowerBound(const BvhModel& a, const fcl::Transform3d& pose_a, const BvhModel& b,
                          const fcl::Transform3d& pose_b, double rel_err, double enough) {
  const double best = enough < std::numeric_limits<double>::infinity() ? enough * (1.0 + rel_err)
                                                                       : std::numeric_limits<double>::max();
  const double found = MeshDistance(a, pose_a, b, pose_b, rel_err, best).found();
  return std::min(enough, std::max(0.0, found) / (1.0 + rel_err));
}

}  // namespace rsec::detail
