#include "batch_plan.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "rsec/core/prm_star.h"
#include "rsec/core/settings_error.h"
#include "rsec/io/scenario_file.h"

namespace rsec::app {

Shard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  const auto number = [&](std::string_view part, unsigned& value) {
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    return !part.empty() && ec == std::errc{} && end == part.data() + part.size();
  };
  const std::string_view all(text);
  if (slash == std::string::npos || !number(all.substr(0, slash), s.index) || !number(all.substr(slash + 1), s.count) ||
      s.count == 0 || s.index >= s.count)
    throw SettingsError("--shard: expected I/N with 0 <= I < N (e.g. 0/4), got '" + text + "'");
  return s;
}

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
  const auto names = batchMethodNames();
  for (const auto& m : methods)
    if (std::ranges::find(names, m) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      throw SettingsError("--methods: unknown '" + m + "' (" + list + ")");
    }
  if (hybrid_k == 0) throw SettingsError("--hybrid-k: must be at least 1");
  if (relax == 0) throw SettingsError("--relax: must be at least 1");
  if (!(relax_stretch >= 1) || !std::isfinite(relax_stretch)) throw SettingsError("--relax-stretch: must be at least 1");
  if (max_stretch && (!(*max_stretch >= 1) || !std::isfinite(*max_stretch)))
    throw SettingsError("--max-stretch: must be at least 1");
  for (double d : spars2_deltas)
    if (!(d > 0 && d <= 1)) throw SettingsError("--spars2-deltas: every sparse delta must be in (0, 1]");
  if (spars2_max_failures == 0) throw SettingsError("--spars2-max-failures: must be at least 1");
  if (spars2_max_seconds && !(*spars2_max_seconds > 0)) throw SettingsError("--spars2-max-seconds: must be positive");
  if (!(rank_timeout > 0)) throw SettingsError("--rank-timeout: must be positive");
}

std::vector<std::string> batchMethodNames() {
  auto names = methodNames();
  std::erase(names, toString(Method::GreedySpanner));
  return names;
}

double estimatedChecks(const Job& job, const BatchSettings& s) {
  const PrmSettings prm = PrmSettings::preset(s.setting, s.vertices, s.k);
  const double k = prm.effectiveK();
  const double generate = 0.8 * static_cast<double>(prm.vertices) * k * 40;
  const double evaluate = (2.0 * static_cast<double>(s.queries) + static_cast<double>(s.connectivity)) * k * 40;
  if (job.original()) return generate + evaluate;
  if (contracts(*job.method)) return (2 + k / 40) * generate + evaluate;
  // ~1,300 checks per sample (easy: 5.3 M for 4,000 samples at delta 0.25),
  // and a sample count growing as delta^-3 (78 k at 0.1).
  if (job.method == Method::Spars2) return 1300.0 * s.spars2_max_failures * 4 * std::pow(0.25 / job.delta, 3) + evaluate;
  return evaluate;
}

std::vector<JobRef> allJobs(const std::vector<BatchRun>& plan) {
  std::vector<JobRef> refs;
  for (std::size_t r = 0; r < plan.size(); ++r)
    for (std::size_t j = 0; j < plan[r].jobs.size(); ++j) refs.push_back({r, j});
  return refs;
}

std::vector<JobRef> shardJobs(const std::vector<BatchRun>& plan, const BatchSettings& s) {
  std::vector<JobRef> refs = allJobs(plan);
  if (s.shard.count == 1) return refs;
  const auto cost = [&](JobRef r) { return estimatedChecks(plan[r.run].jobs[r.job], s); };
  std::stable_sort(refs.begin(), refs.end(), [&](JobRef a, JobRef b) { return cost(a) > cost(b); });
  std::vector<double> load(s.shard.count, 0.0);
  std::vector<JobRef> mine;
  for (JobRef r : refs) {
    const auto least = static_cast<unsigned>(std::min_element(load.begin(), load.end()) - load.begin());
    load[least] += cost(r);
    if (least == s.shard.index) mine.push_back(r);
  }
  std::sort(mine.begin(), mine.end(), [](JobRef a, JobRef b) { return a.run != b.run ? a.run < b.run : a.job < b.job; });
  return mine;
}

std::string settingName(const BatchSettings& s) {
  if (!s.vertices && !s.k) return s.setting;
  std::string name = s.setting;
  if (s.vertices) name += "-n" + std::to_string(*s.vertices);
  if (s.k) name += "-k" + std::to_string(*s.k);
  return name;
}

namespace {
std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}
}  // namespace

std::string Job::id() const {
  const std::string base = scenario + "-run" + std::to_string(run);
  if (original()) return base + "-original";
  const std::string sweep = "-" + heuristic + "-d" + number(drift) + (max_stretch ? "-g" + number(*max_stretch) : "");
  switch (*method) {
    case Method::Rsec: return base + "-rsec" + sweep;
    case Method::Spanner:
    case Method::GreedySpanner: return base + "-spanner-k" + std::to_string(k);
    case Method::Hybrid: return base + "-hybrid-k" + std::to_string(k) + sweep;
    case Method::Relaxed: return base + "-relaxed-n" + std::to_string(relax) + "-s" + number(relax_stretch) + sweep;
    case Method::Spars2: return base + "-spars2-delta" + number(delta);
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
      const Job base{.scenario = label, .run = r, .seed = run.seed};
      run.jobs.push_back(base);
      // One job per value of a method's sweep; `set` fills in the value.
      const auto sweep = [&](Method m, const auto& values, const auto& set) {
        if (!s.runsMethod(m)) return;
        for (const auto& x : values) {
          Job job = base;
          job.method = m;
          set(job, x);
          run.jobs.push_back(job);
        }
      };
      const auto contracting = [&](Method m) {
        for (const auto& h : s.heuristics)
          sweep(m, s.drifts, [&](Job& job, double d) {
            job.heuristic = h, job.drift = d, job.max_stretch = s.max_stretch;
            if (m == Method::Hybrid) job.k = s.hybrid_k;
            if (m == Method::Relaxed) job.relax = s.relax, job.relax_stretch = s.relax_stretch;
          });
      };
      contracting(Method::Rsec);
      sweep(Method::Spanner, s.spanner_k, [](Job& job, unsigned k) { job.k = k; });
      contracting(Method::Hybrid);
      contracting(Method::Relaxed);
      sweep(Method::Spars2, s.spars2_deltas, [](Job& job, double delta) { job.delta = delta; });
      runs.push_back(std::move(run));
    }
  return runs;
}

}  // namespace rsec::app
