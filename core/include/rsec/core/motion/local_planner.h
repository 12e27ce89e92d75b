#pragma once
// Straight-line motions checked as OMPL's DiscreteMotionValidator: the motion
// is split into validSegmentCount segments and the interior states are
// checked in bisection order, so a blocked motion fails early. Both ends are
// taken as valid: every caller has already checked them as vertices.
//
// Safety certificates (Bialkowski, Otte, Karaman, Frazzoli, IJRR 2016): a
// state whose clearance c is known certifies every state of the motion whose
// robot points move less than c from it (the world's displacementBound), so such
// a state is valid without a check. A certificate only skips states that are
// provably valid: every answer is the plain discrete check's.
//
// Each planner counts its own checks, so every job, stage or query set knows
// what it spent, even when several share one CollisionWorld.
#include <atomic>
#include <cstdint>
#include <limits>

#include "rsec/core/world/certificates.h"
#include "rsec/core/motion/detail/stretch_cutoff_tuner.h"
#include "rsec/core/base/executor.h"
#include "rsec/core/world/scenario.h"

namespace rsec {

struct CheckCounts {
  std::uint64_t collision = 0;  // isValid calls
  std::uint64_t distance = 0;   // clearance queries
};

// Sc: Scenario (a rigid body in SE(3)) or RobotScenario (a robot in its joint space).
template <class Sc>
class BasicLocalPlanner {
 public:
  using Space = typename Sc::Space;
  using World = typename Sc::World;
  using State = typename Sc::State;

  BasicLocalPlanner(const Space& space, const World& world, CertificatePolicy certificates = {})
      : space_(space), world_(world), certificates_(certificates) {}

  // The world's answers, counted. Thread-safe. clearance() is a lower bound
  // within the policy's slack (exact when it is 0), and at most `enough`.
  bool isValid(const State& s) const;
  double clearance(const State& s, double enough = std::numeric_limits<double>::infinity()) const;

  // True when every interior state is valid. `clearance_a` and `clearance_b`
  // are the ends' known clearances (0: unknown); with certificates on, states
  // they certify are skipped, and an uncertified stretch long enough for a
  // clearance to pay (detail::StretchCutoffTuner) gets one at its middle
  // rather than plain checks. Stops early (returning false)
  // once `cancelled` is set by another task that already found a failure.
  bool motionValid(const State& a, double clearance_a, const State& b, double clearance_b,
                   const std::atomic<bool>* cancelled = nullptr) const;
  bool motionValid(const State& a, const State& b, const std::atomic<bool>* cancelled = nullptr) const {
    return motionValid(a, 0.0, b, 0.0, cancelled);
  }
  // The same answer by plain checks only, in the same bisection order, taken
  // by the executor's workers from a shared cursor: a motion likely to fail
  // is cheapest to refute this way, and every worker helps refute it.
  bool probeValid(const State& a, double clearance_a, const State& b, double clearance_b,
                  const Executor& executor) const;
  // False when one of the states [from, to) of the bisection order (of the
  // interior the ends' clearances leave) is in collision: plain checks, a
  // cheap refutation; true says nothing of the rest of the motion.
  bool screenValid(const State& a, double clearance_a, const State& b, double clearance_b, int from, int to,
                   const std::atomic<bool>* cancelled = nullptr) const;

  const CertificatePolicy& certificates() const { return certificates_; }
  double displacementBound(const State& a, const State& b) const { return world_.displacementBound(a, b); }
  std::uint64_t callCount() const { return calls_.load(std::memory_order_relaxed); }
  CheckCounts counts() const {
    return {collisions_.load(std::memory_order_relaxed), distances_.load(std::memory_order_relaxed)};
  }

 private:
  struct Interior {
    int n;            // segments
    int lo, hi;       // the interior indices left to check
    double step;      // a segment's displacement bound (certificates only)
  };
  Interior interior(const State& a, double clearance_a, const State& b, double clearance_b) const;
  // motionValid's bisection, a clearance at the middle of each uncertified
  // stretch of more than `cutoff` states.
  bool checkedValid(const State& a, const State& b, const Interior& in, int cutoff,
                    const std::atomic<bool>* cancelled) const;
  template <typename Visit>
  static bool bisect(int lo, int hi, Visit&& visit);
  // How many segments from a state of clearance c its certificate covers.
  int certifiedSegments(double c, double segment_displacement, int n) const;

  const Space& space_;
  const World& world_;
  CertificatePolicy certificates_;
  detail::StretchCutoffTuner cutoffs_;
  mutable std::atomic<std::uint64_t> calls_{0}, collisions_{0}, distances_{0};
};

using LocalPlanner = BasicLocalPlanner<Scenario>;
using JointLocalPlanner = BasicLocalPlanner<RobotScenario>;

}  // namespace rsec
