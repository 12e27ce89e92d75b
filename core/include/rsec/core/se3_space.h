#pragma once
// SE(3) with OMPL's SE3StateSpace semantics: R^3 bounded by a box, SO(3)
// unbounded; distance = |dt| + angle (weights 1 and 1); interpolation is
// linear + slerp; segment counts as OMPL's validSegmentCount.
#include <Eigen/Geometry>
#include <numbers>

#include "rsec/core/random.h"

namespace rsec {

struct State {
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
};

struct Bounds {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  double diagonal() const { return (max - min).norm(); }
  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
};

class SE3Space {
 public:
  static constexpr int kDof = 6;
  static constexpr double kRotationExtent = std::numbers::pi / 2;  // OMPL's SO3 maximum extent
  static constexpr double kDefaultSegmentFraction = 0.01;          // OMPL's default

  explicit SE3Space(Bounds bounds, double segment_fraction = kDefaultSegmentFraction);

  const Bounds& bounds() const { return bounds_; }
  bool inBounds(const State& s) const { return bounds_.contains(s.t); }

  static double rotationDistance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);
  static double distance(const State& a, const State& b) {
    return (a.t - b.t).norm() + rotationDistance(a.q, b.q);
  }
  // At least the largest distance any point of a robot within `robot_radius`
  // of its frame's origin travels along the interpolated motion from a to b:
  // |dt| + radius * (rotation angle). The angle is computed without the
  // small-angle clamp of rotationDistance (and is twice it: OMPL's SO(3)
  // distance is half the rotation angle).
  static double displacementBound(const State& a, const State& b, double robot_radius);
  // As OMPL, interpolate() does not rotate at all below its angle resolution
  // (~9e-5 rad): interior states keep a's orientation, so they may lie this
  // much farther from b than (1 - s)·displacementBound. Zero otherwise.
  static double rotationLag(const State& a, const State& b, double robot_radius);
  static State interpolate(const State& from, const State& to, double t);
  // Number of segments a straight motion is split into for checking.
  unsigned validSegmentCount(const State& a, const State& b) const;
  State sampleUniform(Rng& rng) const;

 private:
  Bounds bounds_;
  double translation_segment_;
  double rotation_segment_;
};

}  // namespace rsec
