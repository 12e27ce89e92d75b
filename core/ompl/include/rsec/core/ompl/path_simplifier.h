#pragma once
// OMPL's own og::PathSimplifier (simplifyMax: vertex reduction, collapsing
// close vertices, shortcutting, B-spline smoothing) on a path in a
// scenario, every change checked by the scenario's collision world through
// OMPL's motion validator at our resolution. Seeded: the same path and seed
// give the same result, whichever thread runs it. Library rsec_core_ompl.
#include <atomic>
#include <cstdint>
#include <vector>

#include "rsec/core/evaluation/evaluation.h"
#include "rsec/core/world/scenario.h"

namespace rsec {

// `path`: states from start to goal, each motion valid. The result keeps
// the start and the goal. Sc: Scenario, or RobotScenario (in OMPL's
// RealVectorStateSpace of its joints, ompl_bridge.h). `checks`, when given,
// counts the collision checks it spends.
template <class Sc>
std::vector<typename Sc::State> simplifyPath(const Sc& scenario, const std::vector<typename Sc::State>& path,
                                             std::uint64_t seed, std::atomic<std::uint64_t>* checks = nullptr);

// The refiner of rsec evaluate --simplify: query i's path simplified with
// seed + i, so its paths in every roadmap are simplified alike.
template <class Sc>
BasicPathRefiner<typename Sc::State> simplifyingRefiner(const Sc& scenario, std::uint64_t seed);

}  // namespace rsec
