#include "common/state_values.h"

#include <cmath>

namespace rsec::app {

std::string stateValuesProblem(std::span<const double> v) {
  if (v.size() != 7) return std::to_string(v.size()) + " numbers, expected 7 (x y z qx qy qz qw)";
  for (double x : v)
    if (!std::isfinite(x)) return "a number is not finite";
  const double norm = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
  if (std::abs(norm - 1) > 1e-3) return "the quaternion (qx qy qz qw) has norm " + std::to_string(norm) + ", not 1";
  return {};
}

State stateFromValues(std::span<const double> v) {
  State s;
  s.t = {v[0], v[1], v[2]};
  s.q = Eigen::Quaterniond(v[6], v[3], v[4], v[5]).normalized();
  return s;
}

std::array<double, 7> valuesOf(const State& s) {
  return {s.t.x(), s.t.y(), s.t.z(), s.q.x(), s.q.y(), s.q.z(), s.q.w()};
}

std::string jointValuesProblem(std::span<const double> v, const JointSpace& j) {
  if (v.size() != valueCount(j))
    return std::to_string(v.size()) + " numbers, expected " + std::to_string(valueCount(j)) + " joint values";
  for (double x : v)
    if (!std::isfinite(x)) return "a joint value is not finite";
  return {};
}

JointState jointStateFromValues(std::span<const double> v) {
  return Eigen::Map<const JointState>(v.data(), static_cast<Eigen::Index>(v.size()));
}

std::vector<double> valuesOf(const JointState& q) { return {q.data(), q.data() + q.size()}; }

}  // namespace rsec::app
