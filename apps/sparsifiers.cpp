#include "sparsifiers.h"

#include <chrono>

#include "json_records.h"
#include "rsec/core/enum_names.h"
#include "rsec/core/settings_error.h"

namespace rsec::app {

namespace {

constexpr NameTable<Method, 6> kMethods{{{Method::Rsec, "rsec"},
                                         {Method::Spanner, "spanner"},
                                         {Method::GreedySpanner, "greedy_spanner"},
                                         {Method::Hybrid, "hybrid"},
                                         {Method::Relaxed, "relaxed"},
                                         {Method::Spars2, "spars2"}}};

Roadmap runRsec(const MethodSettings& m, const Scenario& scenario, Roadmap g, const Executor& executor,
                const ProgressFn& progress, const AttemptObserver& observe, Sparsified& out) {
  Rsec rsec(scenario, m.rsec, executor);
  Roadmap sparse = rsec.run(std::move(g), progress, observe);
  out.rsec = rsec.stats();
  return sparse;
}

}  // namespace

std::string toString(Method m) { return nameOf(kMethods, m); }
Method parseMethod(const std::string& name) { return parseName(kMethods, name, "method"); }
std::vector<std::string> methodNames() { return namesOf(kMethods); }
bool contracts(Method m) { return m == Method::Rsec || m == Method::Hybrid || m == Method::Relaxed; }

void MethodSettings::validate() const {
  if (contracts(method)) rsec.validate();
  if (method == Method::Spanner || method == Method::GreedySpanner || method == Method::Hybrid) spanner.validate();
  if (method == Method::Spars2) spars2.validate();
  // One name per roadmap kind: only `relaxed` leaves neighbours unjoined.
  if (method == Method::Relaxed && rsec.relax == 0) throw SettingsError("relax: the relaxed method needs at least 1");
  if (method != Method::Relaxed && rsec.relax > 0) throw SettingsError("relax: only the relaxed method relaxes");
  if (!contracts(method) && rsec.max_stretch)
    throw SettingsError("max_stretch: only the contracting methods (rsec, hybrid, relaxed) take the stretch guard");
}

std::uint64_t Sparsified::collisionChecks() const {
  return rsec ? rsec->collision_checks : spars2 ? spars2->collision_checks : 0;
}
std::uint64_t Sparsified::distanceQueries() const { return rsec ? rsec->distance_queries : 0; }

Sparsified sparsifyWith(const MethodSettings& m, const Scenario& scenario, Roadmap input,
                        const Executor& executor, const ProgressFn& progress, const AttemptObserver& observe) {
  m.validate();
  const auto t0 = std::chrono::steady_clock::now();
  Sparsified out;
  switch (m.method) {
    case Method::Rsec:
    case Method::Relaxed:
      out.roadmap = runRsec(m, scenario, std::move(input), executor, progress, observe, out);
      out.parameters = toJson(m.rsec);
      out.parameters["method"] = toString(m.method);
      break;
    case Method::Spanner:
      out.roadmap = baswanaSenSpanner(input, m.spanner.k, m.spanner.seed);
      out.parameters = spannerParameters("spanner", m.spanner);
      break;
    case Method::GreedySpanner:
      out.roadmap = greedySpanner(input, m.spanner.stretch);
      out.parameters = spannerParameters("greedy_spanner", m.spanner);
      break;
    case Method::Hybrid: {
      Roadmap spanner = baswanaSenSpanner(input, m.spanner.k, m.spanner.seed);
      out.spanner_edges = spanner.edgeCount();
      out.roadmap = runRsec(m, scenario, std::move(spanner), executor, progress, observe, out);
      out.parameters = toJson(m.rsec);
      out.parameters["method"] = "hybrid";
      out.parameters["spanner_k"] = m.spanner.k;
      out.parameters["spanner_edges"] = out.spanner_edges;
      break;
    }
    case Method::Spars2: {
      Spars2Stats stats;
      out.roadmap = spars2Roadmap(scenario, m.spars2, &stats);
      out.spars2 = stats;
      out.parameters = toJson(m.spars2);
      break;
    }
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace rsec::app
