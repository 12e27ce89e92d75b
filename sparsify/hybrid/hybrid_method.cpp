// The hybrid (the paper's Section V): the Baswana-Sen spanner, then RSEC on
// its output. The stages measure against the spanner's output, where the
// contraction starts, which a stored output does not hold: so `rsec repair`
// cannot follow it later.
#include "contraction/contraction.h"
#include "methods.h"
#include "rsec/core/base/settings_error.h"
#include "rsec/core/spanner/spanner.h"

namespace rsec::sparsify {

namespace {

struct HybridSettings : RsecSettings {
  unsigned spanner_k = 2;  // the spanner stage's k (stretch 2k - 1, checked by its range); its seed is RSEC's
};

Result runHybrid(const HybridSettings& s, Roadmap g, const RunContext& c) {
  Roadmap spanner = baswanaSenSpanner(g, {s.spanner_k, s.seed});
  const std::size_t spanner_edges = spanner.edgeCount();
  std::optional<Roadmap> reference = c.wants_stage_reference ? std::optional(spanner) : std::nullopt;
  Result out = contraction::run<RsecSettings, Scenario>(s, std::move(spanner), c);
  out.facts["spanner_edges"] = spanner_edges;
  out.stage_reference = std::move(reference);
  return out;
}

}  // namespace

Method hybridMethod() {
  using contraction::operator+;
  return Method(MethodSpec<HybridSettings>{
      .name = "hybrid",
      .summary = "the spanner with --hybrid-k, then rsec on its output (the paper's Section V)",
      .vertices = VertexKind::Contracts,
      .params = contraction::params<HybridSettings>() +
                std::vector{param<HybridSettings, &HybridSettings::spanner_k>(
                                "spanner_k", "The spanner stage's k (stretch 2k-1); its seed is --seed")
                                .spelledOnTheCommandLine("hybrid-k")
                                .within(Range::atLeast(1))},
      .run = runHybrid,
      .note = [](const HybridSettings& s, const RoadmapGraph& input) { return spannerKNote(s.spanner_k, input); },
      .repairs_later = false});
}

}  // namespace rsec::sparsify
