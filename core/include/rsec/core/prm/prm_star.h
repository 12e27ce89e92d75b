#pragma once
// k-nearest PRM* in batch form: sample N valid states, find each one's k
// nearest neighbours (or all within a radius) under the space's metric, collect
// the undirected candidate edges once each, validate them with the local
// planner, keep the valid ones. Every stage is a loop of independent pieces
// run by an Executor; sample i draws from its own stream (seed, i), so the
// roadmap is the same with any number of threads.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rsec/core/base/executor.h"
#include "rsec/core/motion/local_planner.h"
#include "rsec/core/base/progress.h"
#include "rsec/core/graph/roadmap.h"
#include "rsec/core/world/scenario.h"

namespace rsec {

// OMPL PRMstar's k: ceil(e·(1 + 1/dof)·ln n).
unsigned prmStarK(std::size_t n, int dof = SE3Space::kDof);

// Which candidate edges PRM* validates.
//  - KNearest: each vertex with its k nearest among all (the union over both
//    ends: average degree above k).
//  - Ompl: OMPL's PRMstar edge set: vertex i (0-based) with its
//    ceil(e(1 + 1/dof) ln(i + 1)) nearest among vertices 0 ... i-1, as
//    KStarStrategy computes it; sparser, the density users get from OMPL.
enum class PrmConnect { KNearest, Ompl };
std::string toString(PrmConnect c);
PrmConnect parsePrmConnect(const std::string& s);  // SettingsError listing the names
std::vector<std::string> prmConnectNames();

struct PrmSettings {
  std::size_t vertices = 5000;
  PrmConnect connect = PrmConnect::KNearest;
  std::optional<unsigned> k;        // nearest neighbours (KNearest); default prmStarK(vertices)
  std::optional<double> radius;     // connect all within this distance instead of k-nearest
  std::uint64_t seed = 1;
  std::size_t max_attempts_per_sample = 100000;
  // Safety certificates: the same roadmap, fewer checks. Not part of the
  // roadmap's parameters, since it cannot change the roadmap.
  CertificateMode certificates = CertificateMode::Auto;

  unsigned effectiveK(int dof = SE3Space::kDof) const { return k.value_or(prmStarK(vertices, dof)); }
  // Throws SettingsError naming the field.
  void validate() const;
  // "normal": 5,000 vertices, default k; "dense": 20,000 vertices, k calibrated
  // for about 1.2 million edges on cubicles; "quick": 1,000 vertices.
  static PrmSettings preset(const std::string& name);  // one of presetNames()
  // The preset with a user's overrides: a new vertex count takes PRM*'s own k
  // for it unless k is given too.
  static PrmSettings preset(const std::string& name, std::optional<std::size_t> vertices, std::optional<unsigned> k);
  static std::vector<std::string> presetNames();
};

struct PrmStats {
  std::size_t candidate_edges = 0;
  std::uint64_t collision_checks = 0;  // this build's own
  std::uint64_t distance_queries = 0;  // vertex clearances and certificates along edges
  double seconds = 0;
  double nearest_seconds = 0;  // spent in nearest-neighbour search
};

// Sc: Scenario or RobotScenario.
template <class Sc>
class BasicPrmStar {
 public:
  using State = typename Sc::State;
  using Roadmap = typename Sc::Roadmap;

  BasicPrmStar(const Sc& scenario, PrmSettings settings, const Executor& executor);
  BasicPrmStar(const Sc&, PrmSettings, const Executor&&) = delete;  // the executor must outlive it
  Roadmap build(const ProgressFn& progress = {});
  const PrmStats& stats() const { return stats_; }
  const PrmSettings& settings() const { return settings_; }

  // The stages, public for tests and benchmarks.
  std::vector<State> sample(const ProgressFn& progress = {}) const;
  std::vector<std::vector<VertexId>> nearest(const std::vector<State>& states) const;
  static std::vector<std::pair<VertexId, VertexId>> candidateEdges(const std::vector<std::vector<VertexId>>& nn);
  std::vector<char> validate(const std::vector<State>& states, const std::vector<std::pair<VertexId, VertexId>>& edges,
                             const ProgressFn& progress = {}) const;
  const BasicLocalPlanner<Sc>& planner() const { return planner_; }

 private:
  const Sc& scenario_;
  PrmSettings settings_;
  const Executor& executor_;
  BasicLocalPlanner<Sc> planner_;
  PrmStats stats_;
};

// Draws a valid state from stream (seed, salt, index), checked by `planner`;
// throws after max_attempts.
template <class Sc>
typename Sc::State sampleValidState(const Sc& scenario, const BasicLocalPlanner<Sc>& planner, std::uint64_t seed,
                                    std::uint64_t salt, std::uint64_t index, std::size_t max_attempts = 100000);

using PrmStar = BasicPrmStar<Scenario>;
using JointPrmStar = BasicPrmStar<RobotScenario>;

}  // namespace rsec
