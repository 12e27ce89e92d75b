#include "rsec/core/spanner/spanner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include "rsec/core/base/random.h"
#include "rsec/core/base/settings_error.h"

namespace rsec {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
constexpr std::uint64_t kClusterSalt = 0xb5;

struct Edge {
  VertexId u, v;
  double w;
};

// The input's edges in (u, v) order, over compacted ids.
std::vector<Edge> edgesOf(const RoadmapGraph& g) {
  std::vector<Edge> edges;
  edges.reserve(g.edgeCount());
  g.forEachEdge([&](VertexId u, VertexId v, double w) { edges.push_back({u, v, w}); });
  return edges;
}

template <class G>
G withEdges(const G& g, const std::vector<Edge>& edges, const std::vector<char>& keep) {
  G out = g;
  for (std::size_t e = 0; e < edges.size(); ++e)
    if (!keep[e]) out.removeEdge(edges[e].u, edges[e].v);
  return out;
}

bool lighter(const Edge& a, VertexId a_other, const Edge& b, VertexId b_other) {
  return a.w != b.w ? a.w < b.w : a_other < b_other;  // ties by the far end: deterministic
}

// Baswana–Sen over the remaining edge set, vertex by vertex.
class BaswanaSen {
 public:
  BaswanaSen(const RoadmapGraph& g, unsigned k, std::uint64_t seed)
      : edges_(edgesOf(g)), alive_(edges_.size(), 1), keep_(edges_.size(), 0), incident_(g.idBound()),
        cluster_(g.idBound()), k_(k), seed_(seed), n_(g.idBound()) {
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      incident_[edges_[e].u].push_back(e);
      incident_[edges_[e].v].push_back(e);
    }
    for (VertexId v = 0; v < n_; ++v) cluster_[v] = v;
  }

  std::vector<char> run() {
    for (unsigned i = 1; i < k_; ++i) phaseOne(i);
    phaseTwo();
    return keep_;
  }
  const std::vector<Edge>& edges() const { return edges_; }

 private:
  VertexId other(std::size_t e, VertexId v) const { return edges_[e].u == v ? edges_[e].v : edges_[e].u; }

  // The lightest remaining edge from v to each neighbouring cluster (of `clusters`).
  std::vector<std::pair<VertexId, std::size_t>> lightestPerCluster(VertexId v, const std::vector<VertexId>& clusters) const {
    std::unordered_map<VertexId, std::size_t> best;
    for (std::size_t e : incident_[v]) {
      if (!alive_[e]) continue;
      const VertexId c = clusters[other(e, v)];
      if (c == kNone) continue;
      auto [it, fresh] = best.emplace(c, e);
      if (!fresh && lighter(edges_[e], other(e, v), edges_[it->second], other(it->second, v))) it->second = e;
    }
    std::vector<std::pair<VertexId, std::size_t>> out(best.begin(), best.end());
    std::sort(out.begin(), out.end());
    return out;
  }

  void dropEdgesTo(VertexId v, VertexId c, const std::vector<VertexId>& clusters) {
    for (std::size_t e : incident_[v])
      if (alive_[e] && clusters[other(e, v)] == c) alive_[e] = 0;
  }

  void phaseOne(unsigned i) {
    const double p = std::pow(static_cast<double>(n_), -1.0 / k_);
    std::vector<char> sampled(n_, 0);
    for (VertexId c = 0; c < n_; ++c) {
      Rng rng = indexedStream(seed_, kClusterSalt + i, c);
      sampled[c] = uniform01(rng) < p;
    }
    const std::vector<VertexId> old = cluster_;
    for (VertexId v = 0; v < n_; ++v) {
      if (old[v] == kNone || sampled[old[v]]) continue;
      const auto adjacent = lightestPerCluster(v, old);
      std::size_t star = kNone;
      for (const auto& [c, e] : adjacent)
        if (sampled[c] && (star == kNone || lighter(edges_[e], other(e, v), edges_[star], other(star, v)))) star = e;
      if (star == kNone) {  // no sampled neighbour: keep one edge to each cluster, leave the clustering
        for (const auto& [c, e] : adjacent) keep_[e] = 1, dropEdgesTo(v, c, old);
        cluster_[v] = kNone;
        continue;
      }
      const VertexId joined = old[other(star, v)];
      keep_[star] = 1;
      cluster_[v] = joined;
      for (const auto& [c, e] : adjacent)
        if (c != joined && lighter(edges_[e], other(e, v), edges_[star], other(star, v))) keep_[e] = 1, dropEdgesTo(v, c, old);
      dropEdgesTo(v, joined, old);
    }
    for (std::size_t e = 0; e < edges_.size(); ++e)  // intra-cluster edges are no longer needed
      if (alive_[e] && cluster_[edges_[e].u] != kNone && cluster_[edges_[e].u] == cluster_[edges_[e].v]) alive_[e] = 0;
  }

  void phaseTwo() {
    for (VertexId v = 0; v < n_; ++v)
      for (const auto& [c, e] : lightestPerCluster(v, cluster_)) keep_[e] = 1;
  }

  std::vector<Edge> edges_;
  std::vector<char> alive_, keep_;
  std::vector<std::vector<std::size_t>> incident_;
  std::vector<VertexId> cluster_;
  unsigned k_;
  std::uint64_t seed_;
  VertexId n_;
};

}  // namespace

void SpannerSettings::validate() const {
  if (k < 1) throw SettingsError("k: must be at least 1");
}

unsigned effectiveSpannerK(unsigned k, std::size_t vertices) {
  return static_cast<unsigned>(std::min<std::size_t>(k, std::max<std::size_t>(1, (vertices + 1) / 2)));
}

template <class G>
G baswanaSenSpanner(const G& input, const SpannerSettings& settings) {
  settings.validate();
  const G g = input.compacted();
  BaswanaSen bs(g, effectiveSpannerK(settings.k, g.vertexCount()), settings.seed);
  const auto keep = bs.run();
  return withEdges(g, bs.edges(), keep);
}

template Roadmap baswanaSenSpanner(const Roadmap&, const SpannerSettings&);
template JointRoadmap baswanaSenSpanner(const JointRoadmap&, const SpannerSettings&);

}  // namespace rsec
