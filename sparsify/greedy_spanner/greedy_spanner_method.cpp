// The greedy t-spanner (core/spanner/greedy_spanner.h): every vertex kept.
#include "methods.h"
#include "rsec/core/spanner/greedy_spanner.h"

namespace rsec::sparsify {

namespace {

template <class Sc>
BasicResult<typename Sc::Roadmap> runGreedySpanner(const GreedySpannerSettings& s, typename Sc::Roadmap g,
                                                   const BasicRunContext<Sc>&) {
  return {greedySpanner(g, s)};
}

}  // namespace

Method greedySpannerMethod() {
  return Method(MethodSpec<GreedySpannerSettings>{
      .name = "greedy_spanner",
      .summary = "the greedy t-spanner: edges by weight, each kept unless a path within t times it exists",
      .vertices = VertexKind::Keeps,
      .params = {param<GreedySpannerSettings, &GreedySpannerSettings::stretch>("stretch", "Stretch t")
                     .spelledOnTheCommandLine("greedy-stretch")
                     .within(Range::atLeast(1))},
      .run = runGreedySpanner<Scenario>,
      .run_joint = runGreedySpanner<RobotScenario>});
}

}  // namespace rsec::sparsify
