#include "rsec/core/spanner/greedy_spanner.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

#include "rsec/core/graph/path_search.h"
#include "rsec/core/base/settings_error.h"

namespace rsec {

void GreedySpannerSettings::validate() const {
  if (!(stretch >= 1.0) || !std::isfinite(stretch)) throw SettingsError("stretch: must be at least 1");
}

template <class G>
G greedySpanner(const G& input, const GreedySpannerSettings& settings) {
  settings.validate();
  G spanner = input.compacted();
  std::vector<std::tuple<double, VertexId, VertexId>> edges;  // by weight, then ends: a fixed order
  spanner.forEachEdge([&](VertexId u, VertexId v, double w) { edges.emplace_back(w, u, v); });
  std::sort(edges.begin(), edges.end());
  for (const auto& [w, u, v] : edges) spanner.removeEdge(u, v);  // the vertices, no edges yet
  BasicPathSearch<G> search(spanner);
  for (const auto& [w, u, v] : edges) {
    const PathEnd from{u, 0.0}, to{v, 0.0};
    if (!search.length({&from, 1}, {&to, 1}, spanner.state(v), settings.stretch * w)) spanner.addEdge(u, v, w);
  }
  return spanner;
}

template Roadmap greedySpanner(const Roadmap&, const GreedySpannerSettings&);
template JointRoadmap greedySpanner(const JointRoadmap&, const GreedySpannerSettings&);

}  // namespace rsec
