#pragma once
// SE(3) with OMPL's SE3StateSpace semantics: R^3 bounded by a box, SO(3)
// unbounded; distance = |dt| + angle (weights 1 and 1); interpolation is
// linear + slerp; segment counts as OMPL's validSegmentCount.
#include <Eigen/Geometry>
#include <numbers>

#include "rsec/core/base/random.h"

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

// SE(3)'s distance as a value (roadmaps and nearest neighbours take one):
// the metric needs no bounds.
struct SE3Metric {
  using State = rsec::State;
  static constexpr int dimension() { return 6; }
  static double distance(const State& a, const State& b);
};

class SE3Space {
 public:
  using State = rsec::State;
  using Metric = SE3Metric;
  static constexpr int kDof = 6;
  static constexpr double kRotationExtent = std::numbers::pi / 2;  // OMPL's SO3 maximum extent
  static constexpr double kDefaultSegmentFraction = 0.01;          // OMPL's default

  explicit SE3Space(Bounds bounds, double segment_fraction = kDefaultSegmentFraction);

  const Bounds& bounds() const { return bounds_; }
  static constexpr int dimension() { return kDof; }
  static Metric metric() { return {}; }
  // The drift bound and the query rules are relative to this.
  double diagonal() const { return bounds_.diagonal(); }
  bool inBounds(const State& s) const { return bounds_.contains(s.t); }

  static double rotationDistance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);
  static double distance(const State& a, const State& b) { return SE3Metric::distance(a, b); }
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
  // The longest valid segment as a share of the space's extent (OMPL's longest valid segment fraction).
  double segmentFraction() const { return rotation_segment_ / kRotationExtent; }
  State sampleUniform(Rng& rng) const;

 private:
  Bounds bounds_;
  double translation_segment_;
  double rotation_segment_;
};

inline double SE3Metric::distance(const State& a, const State& b) {
  return (a.t - b.t).norm() + SE3Space::rotationDistance(a.q, b.q);
}

}  // namespace rsec
