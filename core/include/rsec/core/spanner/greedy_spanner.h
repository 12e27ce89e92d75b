#pragma once
// The greedy t-spanner (Althöfer et al.): edges by ascending weight, each
// kept only when the spanner so far has no path of length <= t·w between its
// ends. It keeps the input's vertices (compacted ids) and a subset of its
// edges; every edge's ends stay within t of their distance in the input.
#include "rsec/core/graph/roadmap.h"

namespace rsec {

struct GreedySpannerSettings {
  double stretch = 3.0;   // t >= 1
  void validate() const;  // throws SettingsError naming the field
};

// G: Roadmap or JointRoadmap.
template <class G>
G greedySpanner(const G& g, const GreedySpannerSettings& settings);

}  // namespace rsec
