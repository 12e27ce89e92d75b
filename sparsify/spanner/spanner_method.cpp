// The paper's SPANNER baseline (core/spanner/spanner.h): every vertex kept.
#include "methods.h"
#include "rsec/core/spanner/spanner.h"

namespace rsec::sparsify {

namespace {

template <class Sc>
BasicResult<typename Sc::Roadmap> runSpanner(const SpannerSettings& s, typename Sc::Roadmap g,
                                             const BasicRunContext<Sc>&) {
  return {baswanaSenSpanner(g, s)};
}

}  // namespace

// Beyond ceil(|V|/2) a larger k promises no more (spanner.h).
std::string spannerKNote(unsigned k, const RoadmapGraph& input) {
  const unsigned used = effectiveSpannerK(k, input.vertexCount());
  if (used >= k) return {};
  return "k " + std::to_string(k) + " is clamped to " + std::to_string(used) +
         " (= ceil(|V|/2)): from there on the stretch bound 2k-1 promises no more than a minimum spanning forest does";
}

Method spannerMethod() {
  return Method(MethodSpec<SpannerSettings>{
      .name = "spanner",
      .summary = "the SPANNER baseline: Baswana-Sen (2k-1)-spanner, every vertex kept",
      .vertices = VertexKind::Keeps,
      .params = {param<SpannerSettings, &SpannerSettings::k>("k", "Stretch parameter k (stretch 2k-1; k = 1 keeps "
                                                                  "every edge)")
                     .spelledOnTheCommandLine("spanner-k")
                     .within(Range::atLeast(1)),
                 param<SpannerSettings, &SpannerSettings::seed>("seed", "Seed of the cluster sampling")
                     .spelledOnTheCommandLine("spanner-seed")},
      .run = runSpanner<Scenario>,
      .run_joint = runSpanner<RobotScenario>,
      .note = [](const SpannerSettings& s, const RoadmapGraph& input) { return spannerKNote(s.k, input); }});
}

}  // namespace rsec::sparsify
