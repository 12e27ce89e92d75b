// A roadmap in a changed scene: revalidating it, planning in it lazily, or
// building a fresh one, by time and by answers. On each built-in, the PRM*
// roadmap of its own scene and RSEC's sparse version meet three changes of
// the world mesh: a box added in the middle of the bounds, the obstacle
// nearest the middle moved by a tenth of the bounds along x, and that
// obstacle removed. Prints a Markdown table.
//   changed_scene [--vertices N] [--queries Q] [--drift D] scenario...
#include <cstdio>
#include <cstring>
#include <map>
#include <numeric>
#include <string>
#include <vector>

#include "rsec/core/base/stopwatch.h"
#include "rsec/core/contraction/rsec.h"
#include "rsec/core/evaluation/evaluation.h"
#include "rsec/core/prm/prm_star.h"
#include "rsec/core/revalidation/lazy_querier.h"
#include "rsec/core/revalidation/revalidation.h"
#include "rsec/io/scenario_file.h"
#include "rsec/parallel/tbb_executor.h"

namespace {

using namespace rsec;

// The mesh's parts: triangles joined by shared vertex positions.
std::vector<std::vector<std::size_t>> partsOf(const TriangleMesh& m) {
  std::map<std::array<double, 3>, std::size_t> id;
  std::vector<std::size_t> parent;
  const auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<std::size_t> vertex(m.vertices.size());
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const auto& v = m.vertices[i];
    const auto [it, fresh] = id.try_emplace({v.x(), v.y(), v.z()}, parent.size());
    if (fresh) parent.push_back(parent.size());
    vertex[i] = it->second;
  }
  for (const auto& t : m.triangles) parent[find(vertex[t[1]])] = parent[find(vertex[t[2]])] = find(vertex[t[0]]);
  std::map<std::size_t, std::vector<std::size_t>> parts;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) parts[find(vertex[m.triangles[t][0]])].push_back(t);
  std::vector<std::vector<std::size_t>> out;
  for (auto& [root, triangles] : parts) out.push_back(std::move(triangles));
  return out;
}

Eigen::Vector3d centreOf(const TriangleMesh& m, const std::vector<std::size_t>& triangles) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t t : triangles)
    for (auto v : m.triangles[t]) sum += m.vertices[v];
  return sum / (3.0 * static_cast<double>(triangles.size()));
}

// The mesh with part `part` moved by `offset`, or left out without one.
TriangleMesh withPart(const TriangleMesh& m, const std::vector<std::size_t>& part,
                      const std::optional<Eigen::Vector3d>& offset) {
  std::vector<char> in(m.triangles.size(), 0);
  for (std::size_t t : part) in[t] = 1;
  TriangleMesh out;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    if (in[t] && !offset) continue;
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (auto v : m.triangles[t]) out.vertices.push_back(m.vertices[v] + (in[t] ? *offset : Eigen::Vector3d::Zero()));
    out.triangles.push_back({base, base + 1, base + 2});
  }
  return out;
}

struct Change {
  std::string name;
  TriangleMesh world;
};

// The three changes; the obstacle moved and removed is the part nearest the
// middle among those of less than a quarter of the triangles (not the walls).
std::vector<Change> changesOf(const ScenarioFile& f, const TriangleMesh& world) {
  const Eigen::Vector3d centre = (f.volume.min + f.volume.max) / 2, extent = f.volume.max - f.volume.min;
  TriangleMesh added = world;
  added.append(makeBox(centre - extent / 10, centre + extent / 10));
  std::vector<Change> out{{"box added", added}};
  const auto parts = partsOf(world);
  const std::vector<std::size_t>* nearest = nullptr;
  for (const auto& p : parts)
    if (4 * p.size() < world.triangles.size() &&
        (!nearest || (centreOf(world, p) - centre).norm() < (centreOf(world, *nearest) - centre).norm()))
      nearest = &p;
  if (!nearest) return out;
  out.push_back({"obstacle moved", withPart(world, *nearest, Eigen::Vector3d(extent.x() / 10, 0, 0))});
  out.push_back({"obstacle removed", withPart(world, *nearest, std::nullopt)});
  return out;
}

struct Answers {
  std::vector<std::optional<std::vector<State>>> paths;
  double seconds = 0;
  std::uint64_t checks = 0;
  std::size_t answered() const {
    return static_cast<std::size_t>(std::count_if(paths.begin(), paths.end(), [](const auto& p) { return p.has_value(); }));
  }
  double meanLength(const Answers& common_with) const {
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < paths.size(); ++i)
      if (paths[i] && common_with.paths[i]) sum += pathLength(*paths[i]), ++n;
    return n ? sum / static_cast<double>(n) : 0;
  }
};

template <class Planner>
Answers answer(const std::vector<Query>& queries, Planner&& plan) {
  Answers a;
  const Stopwatch clock;
  for (const Query& q : queries) a.paths.push_back(plan(q));
  a.seconds = clock.seconds();
  return a;
}

bool samePaths(const Answers& a, const Answers& b) {
  for (std::size_t i = 0; i < a.paths.size(); ++i) {
    if (a.paths[i].has_value() != b.paths[i].has_value()) return false;
    if (a.paths[i] && pathLength(*a.paths[i]) != pathLength(*b.paths[i])) return false;
  }
  return true;
}

void row(const std::string& scenario, const Change& c, const char* kind, const Scenario& changed, const Roadmap& g,
         const std::vector<Query>& queries, const Answers& fresh, double fresh_seconds, const Executor& ex) {
  const Stopwatch revalidation;
  const auto r = revalidate(changed, g, ex, {.certificates = calibrateCertificates(changed, CertificateMode::Auto)});
  const double revalidate_seconds = revalidation.seconds();
  LazyQuerier lazy(changed, g);
  const Answers lazily = answer(queries, [&](const Query& q) { return lazy.planStates(q); });
  const RoadmapQuerier eager(changed, r.roadmap, ex, CertificateMode::Off, lazy.k());
  const Answers revalidated = answer(queries, [&](const Query& q) { return eager.planStates(q); });
  const double n = static_cast<double>(queries.size());
  std::printf("| %s | %s | %s | %zu / %zu | %.3f | %zu / %zu | %.2f | %.0f | %zu | %s | %.2f | %zu | %.3f |\n",
              scenario.c_str(), c.name.c_str(), kind, g.vertexCount(), g.edgeCount(), revalidate_seconds,
              r.figures.lost_vertices, r.figures.lost_edges, 1e3 * lazily.seconds / n,
              static_cast<double>(lazy.counts().collision) / n, lazily.answered(),
              samePaths(lazily, revalidated) ? "yes" : "**no**", fresh_seconds, fresh.answered(),
              lazily.meanLength(fresh) / fresh.meanLength(lazily));
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  PrmSettings prm;
  prm.vertices = 2000;
  std::size_t query_count = 100;
  RsecSettings rsec_settings;
  rsec_settings.drift = 0.08;
  std::vector<std::string> scenarios;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--vertices") && i + 1 < argc) prm.vertices = std::stoul(argv[++i]);
    else if (!std::strcmp(argv[i], "--queries") && i + 1 < argc) query_count = std::stoul(argv[++i]);
    else if (!std::strcmp(argv[i], "--drift") && i + 1 < argc) rsec_settings.drift = std::stod(argv[++i]);
    else scenarios.emplace_back(argv[i]);
  }
  if (scenarios.empty()) scenarios = {"easy", "cubicles", "bugtrap", "alpha"};
  const TbbExecutor ex;
  std::printf("| scenario | change | roadmap | vertices / edges | revalidate s | lost vertices / edges | lazy ms a query | "
              "lazy checks a query | lazy answered | lazy = revalidated | fresh PRM* s | fresh answered | lazy / fresh "
              "length |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& name : scenarios) {
    const ScenarioFile f = parseScenarioFile(resolveScenarioPath(name));
    const ScenarioMeshes meshes = loadScenarioMeshes(f);
    const Scenario own = scenarioOf(f, meshes);
    const Roadmap original = PrmStar(own, prm, ex).build();
    const Roadmap sparse = Rsec(own, rsec_settings, ex).run(original).compacted();
    for (const Change& c : changesOf(f, meshes.world)) {
      const Scenario changed = scenarioOf(f, {meshes.robot, c.world}, EndpointCheck::Skip);
      const auto queries = drawQueries(changed, query_count, 11);
      const Stopwatch build;
      const Roadmap fresh_roadmap = PrmStar(changed, prm, ex).build();
      const double fresh_seconds = build.seconds();
      const RoadmapQuerier fresh_querier(changed, fresh_roadmap, ex);
      const Answers fresh = answer(queries, [&](const Query& q) { return fresh_querier.planStates(q); });
      row(name, c, "PRM*", changed, original, queries, fresh, fresh_seconds, ex);
      row(name, c, ("RSEC d=" + std::to_string(rsec_settings.drift).substr(0, 4)).c_str(), changed, sparse, queries, fresh,
          fresh_seconds, ex);
    }
  }
}
