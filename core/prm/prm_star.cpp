#include "rsec/core/prm/prm_star.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "rsec/core/base/enum_names.h"
#include "rsec/core/graph/nearest.h"
#include "rsec/core/base/settings_error.h"
#include "rsec/core/base/stopwatch.h"

namespace rsec {

namespace {

constexpr std::uint64_t kSampleSalt = 0x5a4d;  // streams of PRM* samples

}  // namespace

unsigned prmStarK(std::size_t n, int dof) {
  const double k = std::numbers::e * (1.0 + 1.0 / dof) * std::log(static_cast<double>(std::max<std::size_t>(n, 2)));
  return static_cast<unsigned>(std::ceil(k));
}

void PrmSettings::validate() const {
  if (vertices < 2) throw SettingsError("vertices: must be at least 2");
  if (k && *k == 0) throw SettingsError("k: must be at least 1");
  if (k && radius) throw SettingsError("k, radius: give one of them, not both");
  if (connect == PrmConnect::Ompl && (k || radius))
    throw SettingsError("connect: ompl computes each vertex's k itself; give neither k nor radius");
  if (radius && !(*radius > 0.0)) throw SettingsError("radius: must be positive");
  if (max_attempts_per_sample == 0) throw SettingsError("max_attempts_per_sample: must be positive");
}

namespace {

constexpr NameTable<PrmConnect, 2> kConnects{{{PrmConnect::KNearest, "knearest"}, {PrmConnect::Ompl, "ompl"}}};

enum class Preset { Normal, Dense, Quick };
constexpr NameTable<Preset, 3> kPresets{{{Preset::Normal, "normal"}, {Preset::Dense, "dense"}, {Preset::Quick, "quick"}}};

}  // namespace

PrmSettings PrmSettings::preset(const std::string& name) {
  PrmSettings s;
  switch (parseName(kPresets, name, "preset")) {
    case Preset::Normal: s.vertices = 5000; break;
    case Preset::Dense:
      s.vertices = 20000;
      s.k = 110;  // calibrated on cubicles for about 1.2 million edges: see docs/ARCHITECTURE.md
      break;
    case Preset::Quick: s.vertices = 1000; break;
  }
  return s;
}

PrmSettings PrmSettings::preset(const std::string& name, std::optional<std::size_t> vertices,
                                std::optional<unsigned> k) {
  PrmSettings s = preset(name);
  if (vertices) {
    s.vertices = *vertices;
    s.k.reset();
  }
  if (k) s.k = k;
  return s;
}

std::vector<std::string> PrmSettings::presetNames() { return namesOf(kPresets); }

std::string toString(PrmConnect c) { return nameOf(kConnects, c); }
PrmConnect parsePrmConnect(const std::string& s) { return parseName(kConnects, s, "connect"); }
std::vector<std::string> prmConnectNames() { return namesOf(kConnects); }

template <class Sc>
typename Sc::State sampleValidState(const Sc& scenario, const BasicLocalPlanner<Sc>& planner, std::uint64_t seed,
                                    std::uint64_t salt, std::uint64_t index, std::size_t max_attempts) {
  Rng rng = indexedStream(seed, salt, index);
  for (std::size_t attempt = 0; attempt < max_attempts; ++attempt) {
    auto s = scenario.space.sampleUniform(rng);
    if (planner.isValid(s)) return s;
  }
  throw std::runtime_error("no valid state found in " + std::to_string(max_attempts) +
                           " samples: is the free space of scenario '" + scenario.name + "' empty?");
}

template <class Sc>
BasicPrmStar<Sc>::BasicPrmStar(const Sc& scenario, PrmSettings settings, const Executor& executor)
    : scenario_(scenario),
      settings_(settings),
      executor_(executor),
      planner_(scenario.space, *scenario.world, calibrateCertificates(scenario, settings.certificates)) {
  settings_.validate();
}

template <class Sc>
auto BasicPrmStar<Sc>::sample(const ProgressFn& progress) const -> std::vector<State> {
  std::vector<State> states(settings_.vertices);
  forEachReporting(executor_, states.size(), "sampling", progress, [&](std::size_t i) {
    states[i] = sampleValidState(scenario_, planner_, settings_.seed, kSampleSalt, i, settings_.max_attempts_per_sample);
  });
  return states;
}

template <class Sc>
std::vector<std::vector<VertexId>> BasicPrmStar<Sc>::nearest(const std::vector<State>& states) const {
  std::vector<std::vector<VertexId>> nn(states.size());
  const int dof = scenario_.space.dimension();
  const unsigned k = settings_.effectiveK(dof);
  const auto metric = scenario_.space.metric();
  executor_.forEach(states.size(), [&](std::size_t i) {
    const auto self = static_cast<std::uint32_t>(i);
    const std::span<const State> earlier(states.data(), i);
    const std::span<const State> all(states);
    const auto found = settings_.connect == PrmConnect::Ompl
                           ? kNearest(metric, earlier, states[i], i ? prmStarK(i + 1, dof) : 0)
                       : settings_.radius ? withinRadius(metric, all, states[i], *settings_.radius, self)
                                          : kNearest(metric, all, states[i], k, self);
    nn[i].reserve(found.size());
    for (const auto& c : found) nn[i].push_back(c.index);
  });
  return nn;
}

template <class Sc>
std::vector<std::pair<VertexId, VertexId>> BasicPrmStar<Sc>::candidateEdges(const std::vector<std::vector<VertexId>>& nn) {
  std::vector<std::pair<VertexId, VertexId>> edges;
  for (VertexId i = 0; i < nn.size(); ++i)
    for (VertexId j : nn[i]) edges.emplace_back(std::min(i, j), std::max(i, j));
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

template <class Sc>
std::vector<char> BasicPrmStar<Sc>::validate(const std::vector<State>& states,
                                    const std::vector<std::pair<VertexId, VertexId>>& edges,
                                    const ProgressFn& progress) const {
  // A vertex's clearance certifies part of each of its edges (all of those
  // with D(u, v) <= c(u) + c(v)): one distance query saves checks on ~k edges.
  std::vector<double> clearance;
  if (planner_.certificates().enabled) {
    clearance.resize(states.size());
    forEachReporting(executor_, states.size(), "vertex clearances", progress,
            [&](std::size_t i) { clearance[i] = planner_.clearance(states[i]); });
  }
  const auto known = [&](VertexId v) { return clearance.empty() ? 0.0 : clearance[v]; };
  std::vector<char> valid(edges.size(), 0);
  forEachReporting(executor_, edges.size(), "validating edges", progress, [&](std::size_t e) {
    const auto [a, b] = edges[e];
    valid[e] = planner_.motionValid(states[a], known(a), states[b], known(b)) ? 1 : 0;
  });
  return valid;
}

template <class Sc>
auto BasicPrmStar<Sc>::build(const ProgressFn& progress) -> Roadmap {
  const Stopwatch clock;
  const auto states = sample(progress);
  const Stopwatch nearest_clock;
  const auto nn = nearest(states);
  stats_.nearest_seconds = nearest_clock.seconds();
  const auto edges = candidateEdges(nn);
  const auto valid = validate(states, edges, progress);

  Roadmap g(scenario_.space.metric());
  for (const auto& s : states) g.addVertex(s);
  for (std::size_t e = 0; e < edges.size(); ++e)
    if (valid[e]) g.addEdge(edges[e].first, edges[e].second);
  stats_.candidate_edges = edges.size();
  stats_.collision_checks = planner_.counts().collision;
  stats_.distance_queries = planner_.counts().distance;
  stats_.seconds = clock.seconds();
  return g;
}

template class BasicPrmStar<Scenario>;
template class BasicPrmStar<RobotScenario>;
template State sampleValidState(const Scenario&, const LocalPlanner&, std::uint64_t, std::uint64_t, std::uint64_t,
                                std::size_t);
template JointState sampleValidState(const RobotScenario&, const JointLocalPlanner&, std::uint64_t, std::uint64_t,
                                     std::uint64_t, std::size_t);

}  // namespace rsec
