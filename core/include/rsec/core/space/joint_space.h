#pragma once
// A robot's joint space R^n with OMPL's RealVectorStateSpace semantics: per
// joint limits, distance sqrt(sum (w_i d_i)^2) (OMPL's with all weights 1),
// linear interpolation, segment counts as OMPL's validSegmentCount on the
// space's diagonal. A continuous joint is an angle in [-pi, pi) as OMPL's
// SO2StateSpace: its difference and interpolation go the short way round,
// and its extent is pi.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "rsec/core/base/random.h"

namespace rsec {

using JointState = Eigen::VectorXd;

struct JointLimits {
  double lower = 0;
  double upper = 0;
  bool continuous = false;  // lower and upper are ignored
  double weight = 1.0;
  std::string name{};  // the URDF's joint name (stored with roadmaps, checked on loading)
};

class JointSpace {
 public:
  using State = JointState;
  using Metric = JointSpace;  // the distance needs the joints' weights and wrapping
  static constexpr double kDefaultSegmentFraction = 0.01;  // OMPL's default

  explicit JointSpace(std::vector<JointLimits> joints, double segment_fraction = kDefaultSegmentFraction);

  int dimension() const { return static_cast<int>(joints_.size()); }
  const JointSpace& metric() const { return *this; }
  const std::vector<JointLimits>& joints() const { return joints_; }
  bool inBounds(const JointState& q) const { return q.size() == dimension() && firstOutOfBounds(q) < 0; }
  // The first joint whose value lies beyond its limits (a continuous one's
  // outside [-pi, pi)), or -1. q has dimension() values.
  int firstOutOfBounds(const JointState& q) const;
  // to - from on joint i: the shorter way round for a continuous joint.
  double difference(int i, double from, double to) const;
  double distance(const JointState& a, const JointState& b) const;
  JointState interpolate(const JointState& from, const JointState& to, double t) const;
  // OMPL's getMaximumExtent: the weighted diagonal of the joint box. The
  // drift bound and the query rules are relative to it, as the paper's are
  // to the workspace's diagonal.
  double diagonal() const { return extent_; }
  unsigned validSegmentCount(const JointState& a, const JointState& b) const;
  // The longest valid segment as a share of the diagonal (OMPL's longest valid segment fraction).
  double segmentFraction() const { return longest_segment_ / extent_; }
  JointState sampleUniform(Rng& rng) const;

 private:
  std::vector<JointLimits> joints_;
  double extent_ = 0;
  double longest_segment_ = 0;
};

}  // namespace rsec
