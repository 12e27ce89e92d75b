#pragma once
// Roadmaps as OMPL's own PRMstar builds them (og::PRMstar on the scenario, or
// og::PRM with a fixed k,
// our collision world as its validity checker, OMPL's motion validator at
// our resolution). OMPL's solve() alternates growing the roadmap (uniform
// samples, each joined to its k(n) nearest) with expanding it (random
// bounce walks from vertices that connect poorly, whose states join as a
// chain), two to one by time; the expansion's chains are why its roadmaps
// have about half the edges of the growth alone (docs/OMPL.md). Time would
// make the roadmap depend on the machine, so the phases here take turns by
// collision checks, until the roadmap has the vertices asked for: the same
// seed gives the same roadmap. How many checks OMPL's timed phases make
// depends on the scene (docs/OMPL.md measures it); the default, three to one,
// is what it makes where checks dominate the time. Library rsec_core_ompl.
#include <cstdint>
#include <optional>

#include "rsec/core/base/progress.h"
#include "rsec/core/graph/roadmap.h"
#include "rsec/core/world/scenario.h"

namespace rsec {

struct OmplPrmStarSettings {
  std::size_t vertices = 5000;
  // Each new vertex's neighbours: PRMstar's k(n) = ceil(e(1 + 1/d) ln n), or
  // this fixed k (og::PRM with setMaxNearestNeighbors, for denser roadmaps).
  std::optional<unsigned> k;
  std::uint64_t seed = 1;                // OMPL's process-wide seed, 1 ... 2^32 - 1
  std::uint64_t growth_checks = 60000;     // collision checks of a growth phase
  std::uint64_t expansion_checks = 20000;  // and of an expansion phase
  bool expand = true;                      // false: growth only (every vertex joined to its k(n) nearest)
  // Phases by time, as solve() has them (0.4 s of growth, 0.2 s of
  // expansion): OMPL's roadmap on this machine, not one a seed fixes.
  bool timed = false;
  void validate() const;                 // throws SettingsError naming the field
};

struct OmplPrmStarStats {
  std::uint64_t collision_checks = 0;
  std::uint64_t growth_checks = 0, expansion_checks = 0;  // the part of each phase
  std::size_t expanded_vertices = 0;  // added by expansion phases
  double seconds = 0;
};

// At least settings.vertices vertices: an expansion's last chain may add a
// few more. Deterministic for a seed, also when several run at once. Sc:
// Scenario (SE3StateSpace) or RobotScenario (RealVectorStateSpace; PRMstar's
// k(n) then uses the joint count, as OMPL's does).
template <class Sc>
// `progress` hears of the milestones after each growth and expansion phase.
typename Sc::Roadmap omplPrmStarRoadmap(const Sc& scenario, const OmplPrmStarSettings& settings,
                                        OmplPrmStarStats* stats = nullptr, const ProgressFn& progress = {});

}  // namespace rsec
