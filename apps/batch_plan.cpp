#include "batch_plan.h"

#include <cctype>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "rsec/core/prm_star.h"
#include "rsec/core/settings_error.h"
#include "rsec/io/scenario_file.h"

namespace rsec::app {

void BatchSettings::applyQuick() {
  setting = "quick";
  runs = 2;
  queries = 30;
  connectivity = 200;
}

void BatchSettings::validate() const {
  if (scenarios.empty()) throw SettingsError("--scenarios: name at least one");
  PrmSettings::preset(setting);  // throws for an unknown one
  if (runs == 0) throw SettingsError("--runs: must be at least 1");
  if (queries == 0) throw SettingsError("--queries: must be at least 1");
  if (jobs == 0) throw SettingsError("--jobs: must be at least 1");
  for (double d : drifts)
    if (!(d > 0)) throw SettingsError("--drifts: every drift bound must be positive");
  for (unsigned k : spanner_k)
    if (k == 0) throw SettingsError("--spanner-k: every k must be at least 1");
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

namespace {

// A scenario's name as a file-name part: characters other than letters,
// digits, '.', '_' and '-' become '_'; a name taken twice gets -2, -3, ...
std::vector<std::string> labelsOf(const std::vector<std::string>& scenarios) {
  std::vector<std::string> labels;
  std::map<std::string, int> taken;
  for (const auto& sc : scenarios) {
    std::string name = parseScenarioFile(resolveScenarioPath(sc)).name;
    for (char& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-') c = '_';
    if (name.empty() || name.front() == '.') name = "scenario" + name;
    const int n = ++taken[name];
    labels.push_back(n == 1 ? name : name + "-" + std::to_string(n));
  }
  return labels;
}

}  // namespace

std::vector<BatchRun> planBatch(const BatchSettings& s) {
  const auto labels = labelsOf(s.scenarios);
  std::vector<BatchRun> runs;
  // Run-major, so that an interrupted batch has every scenario's early runs.
  for (unsigned r = 0; r < s.runs; ++r)
    for (std::size_t i = 0; i < s.scenarios.size(); ++i) {
      const std::string& label = labels[i];
      BatchRun run{s.scenarios[i], label, r, s.seed + r, {}};
      run.jobs.push_back({JobKind::Original, label, r, run.seed, {}, 0, 0});
      for (const auto& h : s.heuristics)
        for (double d : s.drifts) run.jobs.push_back({JobKind::Rsec, label, r, run.seed, h, d, 0});
      for (unsigned k : s.spanner_k) run.jobs.push_back({JobKind::Spanner, label, r, run.seed, {}, 0, k});
      runs.push_back(std::move(run));
    }
  return runs;
}

}  // namespace rsec::app
