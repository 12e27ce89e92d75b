#pragma once
// The sparsification methods, run as `rsec sparsify` and the batch both run
// them: one piece of code per method, whoever calls it. A method's name is
// the generator attribute of the roadmap it makes.
//  - rsec: edge contraction (paper, Algorithm 3).
//  - spanner: Baswana-Sen (2k-1)-spanner; greedy_spanner: greedy t-spanner.
//  - hybrid: the spanner with a small k, then RSEC on its output (the paper's
//    proposal for dense roadmaps, Section V). The spanner keeps every vertex,
//    so RSEC's ancestors and drift bound hold against the original roadmap.
//  - relaxed: RSEC whose contractions may leave up to `relax` neighbours
//    unjoined (the paper's other proposal; RsecSettings::relax).
//  Every contracting method (rsec, hybrid, relaxed) takes the stretch guard
//  (RsecSettings::max_stretch).
//  - spars2: OMPL's SPARStwo on the scenario; it reads no input roadmap.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rsec/core/executor.h"
#include "rsec/core/progress.h"
#include "rsec/core/rsec.h"
#include "rsec/core/spanner.h"
#include "rsec/core/spars2.h"

namespace rsec::app {

enum class Method { Rsec, Spanner, GreedySpanner, Hybrid, Relaxed, Spars2 };
std::string toString(Method m);
Method parseMethod(const std::string& name);  // SettingsError listing the names
std::vector<std::string> methodNames();
bool contracts(Method m);  // rsec, hybrid, relaxed: RSEC runs, with its drift bound and guard

struct MethodSettings {
  Method method = Method::Rsec;
  RsecSettings rsec;        // rsec, hybrid, relaxed
  SpannerSettings spanner;  // spanner (k), greedy_spanner (stretch), hybrid (k)
  Spars2Settings spars2;
  void validate() const;    // the method's own settings; SettingsError naming the field
};

struct Sparsified {
  Roadmap roadmap;
  nlohmann::json parameters;          // what the output records: the method and its settings
  std::optional<RsecStats> rsec;      // rsec, hybrid, relaxed
  std::optional<Spars2Stats> spars2;  // spars2
  std::size_t spanner_edges = 0;      // hybrid: edges left by its spanner stage
  double seconds = 0;
  std::uint64_t collisionChecks() const;
  std::uint64_t distanceQueries() const;
};

// Runs `m` on `input` (spars2 ignores it). Throws SettingsError for bad
// settings. `observe` sees every attempt of the contracting methods.
Sparsified sparsifyWith(const MethodSettings& m, const Scenario& scenario, Roadmap input,
                        const Executor& executor, const ProgressFn& progress = {}, const AttemptObserver& observe = {});

}  // namespace rsec::app
