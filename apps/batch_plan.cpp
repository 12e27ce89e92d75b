#include "batch_plan.h"

#include <cstdio>
#include <stdexcept>

namespace rsec::app {

void BatchSettings::applyQuick() {
  setting = "quick";
  runs = 2;
  queries = 30;
  connectivity = 200;
}

void BatchSettings::validate() const {
  if (scenarios.empty()) throw std::invalid_argument("--scenarios: name at least one");
  if (setting != "normal" && setting != "dense" && setting != "quick")
    throw std::invalid_argument("--setting: unknown '" + setting + "' (normal, dense, quick)");
  if (runs == 0) throw std::invalid_argument("--runs: must be at least 1");
  if (queries == 0) throw std::invalid_argument("--queries: must be at least 1");
  if (jobs == 0) throw std::invalid_argument("--jobs: must be at least 1");
  for (double d : drifts)
    if (!(d > 0)) throw std::invalid_argument("--drifts: every drift bound must be positive");
  for (unsigned k : spanner_k)
    if (k == 0) throw std::invalid_argument("--spanner-k: every k must be at least 1");
}

std::string settingName(const BatchSettings& s) {
  if (!s.vertices && !s.k) return s.setting;
  std::string name = s.setting;
  if (s.vertices) name += "-n" + std::to_string(*s.vertices);
  if (s.k) name += "-k" + std::to_string(*s.k);
  return name;
}

std::string Job::id() const {
  char drift_text[32];
  std::snprintf(drift_text, sizeof drift_text, "%g", drift);
  const std::string base = scenario + "-run" + std::to_string(run);
  switch (kind) {
    case JobKind::Original: return base + "-original";
    case JobKind::Rsec: return base + "-rsec-" + heuristic + "-d" + drift_text;
    case JobKind::Spanner: return base + "-spanner-k" + std::to_string(k);
  }
  return base;
}

std::vector<BatchRun> planBatch(const BatchSettings& s) {
  std::vector<BatchRun> runs;
  // Run-major, so that an interrupted batch has every scenario's early runs.
  for (unsigned r = 0; r < s.runs; ++r)
    for (const auto& scenario : s.scenarios) {
      BatchRun run{scenario, r, s.seed + r, {}};
      run.jobs.push_back({JobKind::Original, scenario, r, run.seed, {}, 0, 0});
      for (const auto& h : s.heuristics)
        for (double d : s.drifts) run.jobs.push_back({JobKind::Rsec, scenario, r, run.seed, h, d, 0});
      for (unsigned k : s.spanner_k) run.jobs.push_back({JobKind::Spanner, scenario, r, run.seed, {}, 0, k});
      runs.push_back(std::move(run));
    }
  return runs;
}

}  // namespace rsec::app
