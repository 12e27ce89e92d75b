#include "rsec/core/space/joint_space.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace rsec {
namespace {

constexpr double kPi = std::numbers::pi;

// Into [-pi, pi), as SO2StateSpace::enforceBounds.
double wrapAngle(double a) {
  double v = std::fmod(a, 2.0 * kPi);
  if (v < -kPi) v += 2.0 * kPi;
  else if (v >= kPi) v -= 2.0 * kPi;
  return v;
}

double extentOf(const JointLimits& j) { return j.continuous ? kPi : j.upper - j.lower; }

}  // namespace

JointSpace::JointSpace(std::vector<JointLimits> joints, double segment_fraction) : joints_(std::move(joints)) {
  if (joints_.empty()) throw std::invalid_argument("a joint space needs at least one joint");
  if (!(segment_fraction > 0.0 && segment_fraction <= 1.0))
    throw std::invalid_argument("segment fraction must lie in (0, 1]");
  double sum = 0;
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const JointLimits& j = joints_[i];
    if (!j.continuous && !(j.upper > j.lower))
      throw std::invalid_argument("joint " + std::to_string(i) + ": upper limit must exceed lower");
    if (!(j.weight > 0.0 && std::isfinite(j.weight)))
      throw std::invalid_argument("joint " + std::to_string(i) + ": weight must be positive");
    sum += std::pow(j.weight * extentOf(j), 2);
  }
  extent_ = std::sqrt(sum);
  longest_segment_ = segment_fraction * extent_;
}

int JointSpace::firstOutOfBounds(const JointState& q) const {
  for (int i = 0; i < dimension(); ++i) {
    const JointLimits& j = joints_[i];
    if (j.continuous ? !(q[i] >= -kPi && q[i] < kPi) : !(q[i] >= j.lower && q[i] <= j.upper)) return i;
  }
  return -1;
}

double JointSpace::difference(int i, double from, double to) const {
  return joints_[i].continuous ? wrapAngle(to - from) : to - from;
}

double JointSpace::distance(const JointState& a, const JointState& b) const {
  double sum = 0;
  for (int i = 0; i < dimension(); ++i) sum += std::pow(joints_[i].weight * difference(i, a[i], b[i]), 2);
  return std::sqrt(sum);
}

JointState JointSpace::interpolate(const JointState& from, const JointState& to, double t) const {
  JointState q(dimension());
  for (int i = 0; i < dimension(); ++i) {
    q[i] = from[i] + t * difference(i, from[i], to[i]);
    if (joints_[i].continuous) q[i] = wrapAngle(q[i]);
  }
  return q;
}

unsigned JointSpace::validSegmentCount(const JointState& a, const JointState& b) const {
  return static_cast<unsigned>(std::ceil(distance(a, b) / longest_segment_));
}

JointState JointSpace::sampleUniform(Rng& rng) const {
  JointState q(dimension());
  for (int i = 0; i < dimension(); ++i) {
    const JointLimits& j = joints_[i];
    q[i] = j.continuous ? -kPi + 2.0 * kPi * uniform01(rng) : j.lower + (j.upper - j.lower) * uniform01(rng);
  }
  return q;
}

}  // namespace rsec
