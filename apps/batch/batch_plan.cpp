#include "batch/batch_plan.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "rsec/core/prm/prm_star.h"
#include "rsec/core/base/settings_error.h"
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
  ompl_phases.validate(generator);
  if (queries == 0) throw SettingsError("--queries: must be at least 1");
  if (!(rank_timeout > 0)) throw SettingsError("--rank-timeout: must be positive");
}

const std::vector<std::string>& BatchSettings::valuesOf(const Axis& a) const {
  const auto given = sweeps.find(a.option);
  return given != sweeps.end() ? given->second : a.values;
}

namespace {
// Collision checks per candidate motion, of PRM* and of a query's joins:
// certificates and early failures leave few (fitted on the dense batch's
// job times, run alone).
constexpr double kChecksPerMotion = 8;
}  // namespace

double estimatedChecks(const Job& job, const BatchSettings& s) {
  const PrmSettings prm = PrmSettings::preset(s.setting, s.vertices, s.k);
  const double k = prm.effectiveK();
  const double generate = 0.8 * static_cast<double>(prm.vertices) * k * kChecksPerMotion;
  const double evaluate =
      (2.0 * static_cast<double>(s.queries) + static_cast<double>(s.connectivity)) * k * kChecksPerMotion;
  if (job.original()) return generate + evaluate;
  return costOf(*job.settings, {static_cast<double>(prm.vertices), k, generate}) + evaluate;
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
  std::string name = s.setting;
  if (s.vertices) name += "-n" + std::to_string(*s.vertices);
  if (s.k) name += "-k" + std::to_string(*s.k);
  if (s.generator == Generator::OmplPrmStar) name += "-ompl";
  return name;
}

std::string Job::id() const {
  std::string id = scenario + "-run" + std::to_string(run) + "-" + (original() ? "original" : method->name());
  if (original()) return id;
  const Settings defaults = method->defaults();
  for (const Axis& a : batchMethod(*method).sweep) {
    const auto value = method->text(*settings, a.param);
    if (!a.id || !value || (a.omit_default && value == method->text(defaults, a.param))) continue;
    id += "-" + *a.id + *value;
  }
  return id;
}

namespace {

// A scenario's name as a file-name part: characters other than letters,
// digits, '.', '_' and '-' become '_'; a name taken twice gets -2, -3, ...
std::vector<std::string> labelsOf(const std::vector<std::string>& scenarios) {
  std::vector<std::string> labels;
  std::map<std::string, int> taken;
  for (const auto& sc : scenarios) {
    std::string name = scenarioName(sc);
    for (char& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-') c = '_';
    if (name.empty() || name.front() == '.') name = "scenario" + name;
    const int n = ++taken[name];
    labels.push_back(n == 1 ? name : name + "-" + std::to_string(n));
  }
  return labels;
}

}  // namespace

namespace {

// The method's jobs of one run: every combination of its axes' values, the
// first axis outermost. A bad value is a SettingsError naming its option.
void addSweep(const Method& m, const Job& base, const BatchSettings& s, std::vector<Job>& jobs) {
  Settings start = m.defaults();
  if (m.has("seed")) m.set(start, "seed", std::to_string(base.seed));
  if (m.has("certificates")) m.set(start, "certificates", toString(s.certificates));
  std::vector<Settings> points{start};
  for (const Axis& a : batchMethod(m).sweep) {
    const auto& values = s.valuesOf(a);
    if (values.empty()) continue;
    std::vector<Settings> next;
    for (const Settings& p : points)
      for (const auto& v : values) {
        Settings q = p;
        try {
          m.set(q, a.param, v);
        } catch (const SettingsError& e) {
          throw SettingsError("--" + a.option + ": " + e.what());
        }
        next.push_back(std::move(q));
      }
    points = std::move(next);
  }
  for (Settings& p : points) {
    try {
      m.validate(p);
    } catch (const SettingsError& e) {
      throw SettingsError("--methods " + m.name() + ": " + e.what());
    }
    Job job = base;
    job.method = &m;
    job.settings = std::move(p);
    jobs.push_back(std::move(job));
  }
}

}  // namespace

std::vector<BatchRun> planBatch(const BatchSettings& s) {
  const auto labels = labelsOf(s.scenarios);
  for (std::size_t i = 0; i < s.scenarios.size(); ++i)
    if (isRobotScenario(s.scenarios[i]))
      for (const Method* m : s.methods)
        if (!m->takesRobots())
          throw SettingsError("--methods " + m->name() + ": takes a rigid body's roadmap so far, and " + labels[i] +
                              " is a robot's scenario");
  std::vector<BatchRun> runs;
  // Run-major, so that an interrupted batch has every scenario's early runs.
  for (unsigned r = 0; r < s.runs; ++r)
    for (std::size_t i = 0; i < s.scenarios.size(); ++i) {
      BatchRun run{s.scenarios[i], labels[i], r, s.seed + r, {}};
      const Job base{.scenario = labels[i], .run = r, .seed = run.seed};
      run.jobs.push_back(base);
      for (const Method& m : methods())  // in the registry's order, whatever the option's
        if (s.runsMethod(m)) addSweep(m, base, s, run.jobs);
      runs.push_back(std::move(run));
    }
  return runs;
}

}  // namespace rsec::app
