#pragma once
// Header-only bridge to OMPL for the tests and benchmarks that compare with
// it (rsec_core itself does not link OMPL): state conversion, and OMPL set up
// on an rsec scenario (SE3StateSpace with the scenario's bounds, or a
// RealVectorStateSpace of the robot's joint limits; our collision world as
// validity checker, the space's motion resolution). Functions that take the
// space or the scenario serve both kinds.
#include <atomic>

#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <mutex>
#include <vector>

#include "rsec/core/graph/roadmap.h"
#include "rsec/core/world/scenario.h"
#include "rsec/core/base/settings_error.h"

namespace rsec::ompl_bridge {

inline State fromOmpl(const ompl::base::State* s) {
  const auto* se3 = s->as<ompl::base::SE3StateSpace::StateType>();
  const auto& r = se3->rotation();
  State out;
  out.t = {se3->getX(), se3->getY(), se3->getZ()};
  out.q = Eigen::Quaterniond(r.w, r.x, r.y, r.z);
  return out;
}

inline void toOmpl(const State& s, ompl::base::State* out) {
  auto* se3 = out->as<ompl::base::SE3StateSpace::StateType>();
  se3->setXYZ(s.t.x(), s.t.y(), s.t.z());
  auto& r = se3->rotation();
  r.x = s.q.x(), r.y = s.q.y(), r.z = s.q.z(), r.w = s.q.w();
}

inline std::shared_ptr<ompl::base::SE3StateSpace> omplSpace(const Bounds& b) {
  auto space = std::make_shared<ompl::base::SE3StateSpace>();
  ompl::base::RealVectorBounds bounds(3);
  for (int i = 0; i < 3; ++i) bounds.setLow(i, b.min[i]), bounds.setHigh(i, b.max[i]);
  space->setBounds(bounds);
  space->setup();
  return space;
}

inline std::shared_ptr<ompl::base::SE3StateSpace> omplSpace(const SE3Space& s) { return omplSpace(s.bounds()); }
inline State fromOmpl(const ompl::base::State* s, const SE3Space&) { return fromOmpl(s); }
// OMPL keeps SO(3) states unit to its own rounding; ours are unit to ours.
inline State normalized(State s) {
  s.q.normalize();
  return s;
}

// OMPL's RealVectorStateSpace measures as JointSpace does only with every
// weight 1 and no continuous joint (a compound with SO2 parts would sum the
// parts' distances, not their squares): other joint spaces are refused.
inline std::shared_ptr<ompl::base::RealVectorStateSpace> omplSpace(const JointSpace& j) {
  const auto n = static_cast<unsigned>(j.dimension());
  ompl::base::RealVectorBounds bounds(n);
  for (unsigned i = 0; i < n; ++i) {
    const JointLimits& l = j.joints()[i];
    if (l.continuous || l.weight != 1.0)
      throw SettingsError("joint " + l.name + ": " + (l.continuous ? "continuous" : "weighted") +
                          "; OMPL's RealVectorStateSpace takes bounded joints of weight 1 only");
    bounds.setLow(i, l.lower), bounds.setHigh(i, l.upper);
  }
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(n);
  space->setBounds(bounds);
  space->setup();
  return space;
}

inline JointState fromOmpl(const ompl::base::State* s, const JointSpace& j) {
  const double* values = s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
  return Eigen::Map<const JointState>(values, j.dimension());
}

inline void toOmpl(const JointState& q, ompl::base::State* out) {
  Eigen::Map<JointState>(out->as<ompl::base::RealVectorStateSpace::StateType>()->values, q.size()) = q;
}
inline JointState normalized(JointState q) { return q; }

// OMPL's checks of the scenario's world; counted into `checks` when given.
template <class Sc>
ompl::base::SpaceInformationPtr omplSpaceFor(const Sc& s, std::atomic<std::uint64_t>* checks = nullptr) {
  auto si = std::make_shared<ompl::base::SpaceInformation>(omplSpace(s.space));
  si->setStateValidityChecker([&s, checks](const ompl::base::State* st) {
    if (checks) checks->fetch_add(1, std::memory_order_relaxed);
    return s.world->isValid(fromOmpl(st, s.space));
  });
  si->setStateValidityCheckingResolution(s.space.segmentFraction());
  si->setup();
  return si;
}

// OMPL's seed is process-wide: a planner that must give the same roadmap for
// a seed reseeds it and draws every generator it will use while holding this
// lock (the returned one), then runs without it. OMPL logs an error when the
// seed changes after generators were drawn, although the reseed itself takes
// effect (RandomNumbers.cpp, setSeed): it is kept quiet.
inline std::unique_lock<std::mutex> reseedOmpl(std::uint64_t seed) {
  static std::mutex m;
  std::unique_lock lock(m);
  ompl::msg::noOutputHandler();
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
  ompl::msg::restorePreviousOutputHandler();
  return lock;
}

// A planner's roadmap: its vertices as original vertices, each undirected
// edge once (OMPL's PRM family stores both directions).
template <class Space>
BasicRoadmap<typename Space::Metric> roadmapOf(const ompl::base::PlannerData& data, const Space& space) {
  BasicRoadmap<typename Space::Metric> g(space.metric());
  for (unsigned i = 0; i < data.numVertices(); ++i) g.addVertex(normalized(fromOmpl(data.getVertex(i).getState(), space)));
  std::vector<unsigned> out;
  for (unsigned i = 0; i < data.numVertices(); ++i) {
    out.clear();
    data.getEdges(i, out);
    for (unsigned j : out) g.addEdge(i, j);  // addEdge keeps one of the two
  }
  return g;
}

}  // namespace rsec::ompl_bridge
