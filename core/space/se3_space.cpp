#include "rsec/core/space/se3_space.h"

#include <cmath>
#include <stdexcept>

namespace rsec {

SE3Space::SE3Space(Bounds bounds, double segment_fraction)
    : bounds_(bounds),
      translation_segment_(segment_fraction * bounds.diagonal()),
      rotation_segment_(segment_fraction * kRotationExtent) {
  if (!(segment_fraction > 0.0 && segment_fraction <= 1.0))
    throw std::invalid_argument("segment fraction must lie in (0, 1]");
  if (!((bounds.max.array() > bounds.min.array()).all()))
    throw std::invalid_argument("bounds must have max > min on every axis");
}

double SE3Space::rotationDistance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  // As OMPL's SO3StateSpace::distance: q and -q are the same rotation.
  const double dq = std::fabs(a.coeffs().dot(b.coeffs()));
  return dq > 1.0 - 1e-9 ? 0.0 : std::acos(dq);
}

double SE3Space::displacementBound(const State& a, const State& b, double robot_radius) {
  const Eigen::Quaterniond r = a.q.conjugate() * b.q;
  const double angle = 2.0 * std::atan2(r.vec().norm(), std::fabs(r.w()));
  constexpr double kRounding = 1e-9;  // relative: a bound must never fall short by a rounding error
  return ((a.t - b.t).norm() + robot_radius * angle) * (1.0 + kRounding);
}

double SE3Space::rotationLag(const State& a, const State& b, double robot_radius) {
  if (rotationDistance(a.q, b.q) > 0.0) return 0.0;
  return displacementBound(State{a.t, a.q}, State{a.t, b.q}, robot_radius);
}

State SE3Space::interpolate(const State& from, const State& to, double t) {
  State s;
  s.t = from.t + t * (to.t - from.t);
  // As OMPL's SO3StateSpace::interpolate: slerp along the shorter arc.
  const double dot = from.q.coeffs().dot(to.q.coeffs());
  const double theta = rotationDistance(from.q, to.q);
  if (theta > 1e-9) {
    const double d = 1.0 / std::sin(theta);
    const double s0 = std::sin((1.0 - t) * theta);
    double s1 = std::sin(t * theta);
    if (dot < 0) s1 = -s1;
    s.q.coeffs() = (from.q.coeffs() * s0 + to.q.coeffs() * s1) * d;
  } else {
    s.q = from.q;
  }
  return s;
}

unsigned SE3Space::validSegmentCount(const State& a, const State& b) const {
  const auto nt = static_cast<unsigned>(std::ceil((a.t - b.t).norm() / translation_segment_));
  const auto nr = static_cast<unsigned>(std::ceil(rotationDistance(a.q, b.q) / rotation_segment_));
  return std::max(nt, nr);
}

State SE3Space::sampleUniform(Rng& rng) const {
  State s;
  for (int i = 0; i < 3; ++i)
    s.t[i] = bounds_.min[i] + uniform01(rng) * (bounds_.max[i] - bounds_.min[i]);
  // Shoemake's uniform rotation, as OMPL's SO3 sampler.
  const double x0 = uniform01(rng);
  const double r1 = std::sqrt(1.0 - x0), r2 = std::sqrt(x0);
  const double t1 = 2.0 * std::numbers::pi * uniform01(rng);
  const double t2 = 2.0 * std::numbers::pi * uniform01(rng);
  s.q = Eigen::Quaterniond(std::cos(t2) * r2, std::sin(t1) * r1, std::cos(t1) * r1, std::sin(t2) * r2);
  return s;
}

}  // namespace rsec
