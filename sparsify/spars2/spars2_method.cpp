// OMPL's SPARStwo (core/ompl/spars2.h): builds its own roadmap of the
// scenario, reading only the input's scenario and size.
#include "methods.h"
#include "rsec/core/ompl/spars2.h"

namespace rsec::sparsify {

namespace {

Result runSpars2(const Spars2Settings& s, Roadmap, const RunContext& c) {
  Spars2Stats stats;
  Result out;
  out.roadmap = spars2Roadmap(c.scenario, s, &stats, c.progress);
  out.stats = figuresOf(stats);
  out.collision_checks = stats.collision_checks;
  return out;
}

}  // namespace

Method spars2Method() {
  using S = Spars2Settings;
  return Method(MethodSpec<S>{
      .name = "spars2",
      .summary = "OMPL's SPARStwo on the scenario (reads only the input's scenario and size)",
      .vertices = VertexKind::Makes,
      .params = {param<S, &S::stretch>("stretch", "Stretch factor t")
                     .spelledOnTheCommandLine("spars2-stretch")
                     .within(Range::above(1)),
                 param<S, &S::sparse_delta>("sparse_delta",
                                            "Visibility range, a share of the space's maximum extent (OMPL's default)")
                     .within(Range::between(0, 1, true, false)),
                 param<S, &S::dense_delta>("dense_delta",
                                           "Interface range, a share of the maximum extent, below sparse_delta "
                                           "(OMPL's default)")
                     .within(Range::above(0)),
                 param<S, &S::max_failures>("max_failures",
                                            "Stop after this many samples in a row add nothing (the deterministic stop)")
                     .within(Range::atLeast(1)),
                 param<S, &S::max_seconds>("max_seconds",
                                           "Also stop after this many seconds (the roadmap then depends on timing)")
                     .spelledOnTheCommandLine("spars2-max-seconds")
                     .within(Range::above(0)),
                 param<S, &S::seed>("seed", "OMPL's seed")
                     .spelledOnTheCommandLine("spars2-seed")
                     .within(Range::between(1, 4294967295.0, false, false))},
      .run = runSpars2});
}

}  // namespace rsec::sparsify
