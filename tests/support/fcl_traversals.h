#pragma once
// FCL's own answers for two meshes, to hold rsec's walks of FCL's traversals
// (detail::inContact, detail::distanceLowerBound) to: fcl::collide, and FCL's
// distance traversal node driven with rel_err and a start (as fcl::distance
// cannot be: it leaves the node's rel_err at 0).
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/detail/traversal/collision_node.h>
#include <fcl/narrowphase/detail/traversal/distance/mesh_distance_traversal_node.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "rsec/core/space/se3_space.h"
#include "rsec/core/world/detail/fcl_models.h"

namespace rsec::test {

// A rigid body placed at a state, as CollisionWorld places its robot.
inline fcl::Transform3d poseOf(const State& s) {
  fcl::Transform3d pose = fcl::Transform3d::Identity();
  pose.linear() = s.q.normalized().toRotationMatrix();
  pose.translation() = s.t;
  return pose;
}

// Uniform in [lo, hi], any orientation.
inline fcl::Transform3d randomPose(std::mt19937& rng, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  std::normal_distribution<double> n;
  fcl::Transform3d pose = fcl::Transform3d::Identity();
  for (int k = 0; k < 3; ++k) pose.translation()[k] = std::uniform_real_distribution<double>(lo[k], hi[k])(rng);
  pose.linear() = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
  return pose;
}

// fcl::collide's answer, nothing before it.
inline bool fclInContact(const detail::BvhModel& a, const fcl::Transform3d& pa, const detail::BvhModel& b,
                         const fcl::Transform3d& pb) {
  fcl::CollisionResultd result;
  fcl::collide(&a, pa, &b, pb, fcl::CollisionRequestd(), result);
  return result.isCollision();
}

inline double fclNodeDistance(const detail::BvhModel& a, const fcl::Transform3d& pa, const detail::BvhModel& b,
                              const fcl::Transform3d& pb, double rel_err, double enough) {
  const fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  if (enough < std::numeric_limits<double>::infinity()) result.min_distance = enough * (1.0 + rel_err);
  fcl::detail::MeshDistanceTraversalNodeOBBRSS<double> node;
  fcl::detail::initialize(node, a, pa, b, pb, request, result);
  node.rel_err = rel_err;
  node.abs_err = rel_err > 0 ? std::numeric_limits<double>::infinity() : 0.0;
  fcl::detail::distance(&node);
  return std::min(enough, std::max(0.0, result.min_distance) / (1.0 + rel_err));
}

// Expects rsec's contact and distances equal to FCL's, to the bit, for every
// pose pair, at rel_err 0 and 0.5 and each of `enoughs` (and no bound);
// returns how many pairs touch.
inline int expectFclsAnswers(const detail::BvhModel& a, const detail::BvhModel& b,
                             const std::vector<std::pair<fcl::Transform3d, fcl::Transform3d>>& poses,
                             std::vector<double> enoughs) {
  enoughs.push_back(std::numeric_limits<double>::infinity());
  int touching = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto& [pa, pb] = poses[i];
    const bool contact = fclInContact(a, pa, b, pb);
    EXPECT_EQ(detail::inContact(a, pa, b, pb), contact) << "pose " << i;
    touching += contact;
    for (const double rel_err : {0.0, 0.5})
      for (const double enough : enoughs)
        EXPECT_EQ(detail::distanceLowerBound(a, pa, b, pb, rel_err, enough),
                  fclNodeDistance(a, pa, b, pb, rel_err, enough))
            << "pose " << i << ", rel_err " << rel_err << ", enough " << enough;
  }
  return touching;
}

}  // namespace rsec::test
