#pragma once
// The SPANNER baseline (Marble and Bekris): keep the vertices, drop edges,
// by the Baswana–Sen randomized (2k−1)-spanner for weighted graphs, seeded.
// It returns a roadmap with the input's vertices (compacted ids) and a
// subset of its edges.
#include <cstdint>

#include "rsec/core/graph/roadmap.h"

namespace rsec {

struct SpannerSettings {
  unsigned k = 2;          // stretch 2k − 1; k = 1 keeps every edge
  std::uint64_t seed = 1;  // the cluster sampling's
  void validate() const;   // throws SettingsError naming the field
};

// Each k costs k − 1 passes over the edges, and k ≥ |V|/2 promises nothing
// more than a minimum spanning forest does (its path between the ends of an
// edge has fewer than |V| edges, none heavier than that edge: stretch
// 2k − 1 ≥ |V| − 1), so k is clamped to ⌈|V|/2⌉. Below that a larger k still
// gives a sparser spanner in practice (normal cubicles: 2.46 at k = 13, 2.62
// at k = 24), even past the size bound's optimum at ⌈log₂|V|⌉.
unsigned effectiveSpannerK(unsigned k, std::size_t vertices);
// Runs with effectiveSpannerK(k, |V|).
// G: Roadmap or JointRoadmap.
template <class G>
G baswanaSenSpanner(const G& g, const SpannerSettings& settings);

}  // namespace rsec
