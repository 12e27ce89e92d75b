// The batch's entries of the registry's methods: sweeps, curves, cost models.
#include "batch/batch_methods.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace rsec::app {

namespace {

double number(const Settings& s, const std::string& param) {
  const auto j = s.method().value(s, param);
  return j && j->is_number() ? j->get<double>() : 0.0;
}

// Every contracting method's sweep: each edge order at each drift bound,
// with the guard, the repair and the re-insertion rule when given.
std::vector<Axis> contractionSweep() {
  return {{"heuristic", "heuristics", {"deg_sum"}, "Edge orders of the contracting methods", "", "", false, false},
          {"drift", "drifts", {"0.01", "0.02", "0.04", "0.08", "0.16"},
           "Drift bounds of the contracting methods (the paper's tables use 0.01,0.02,0.04,0.08,0.16, see "
           "results/README.md)",
           "d", std::nullopt, true, false},
          {"max_stretch", "max-stretch", {}, "Stretch guards of the contracting methods (default: none); job ids "
                                             "then end in -gT",
           "g", "guard ", false, false},
          {"repair_stretch", "repair-stretch", {}, "Global stretch repairs of the contracting methods (default: "
                                                   "none); job ids then end in -rT",
           "r", "repair ", false, false},
          {"repair_queries", "repair-queries", {}, "Training queries of the stretch repair (default: none); job ids "
                                                   "then end in -qN",
           "q", "queries ", false, true},
          {"reinsert", "reinsert", {"paper"}, "Re-insertion rules of the contracting methods (paper, changed, off)",
           "", "", false, true},
          {"redraws", "redraws", {}, "Re-draws under the changed rule (default 2)", "redraws", "redraws=", false, true}};
}

template <typename... Extra>
std::vector<Axis> contractionSweepAfter(Extra... extra) {
  std::vector<Axis> axes{extra...};
  const auto rest = contractionSweep();
  axes.insert(axes.end(), rest.begin(), rest.end());
  return axes;
}

// An RSEC job costs about five PRM* builds at large drift, at any k (its
// time grows as |E| at PRM*'s k and at k = 110, perf/cost_curve.sh; fitted
// on the dense batch's job times, run alone), and less at small drift,
// where fewer contractions pass: its time rises about linearly to d = 0.05
// and then flattens (the job files of the normal and dense batches).
double contractionCost(const Settings& s, const CostInputs& in) {
  constexpr double kBuilds = 5;
  return kBuilds * in.generate_checks * std::clamp(number(s, "drift") / 0.05, 0.1, 1.0);
}

const std::map<std::string, BatchMethod>& entries() {
  static const std::map<std::string, BatchMethod> all{
      {"rsec", {contractionSweep(), "RSEC", contractionCost}},
      {"spanner",
       {{{"k", "spanner-k", {"1", "2", "3", "4", "6", "8", "12", "16", "24"}, "SPANNER k values (stretch 2k-1)", "k",
          std::nullopt, true, false}},
        "SPANNER"}},
      {"hybrid",
       {contractionSweepAfter(Axis{"spanner_k", "hybrid-k", {"2"}, "hybrid: the spanner's k before RSEC", "k", "k=",
                                   false, false}),
        "hybrid", contractionCost}},
      {"relaxed",
       {contractionSweepAfter(
            Axis{"relax", "relax", {"2"}, "relaxed: neighbours a contraction may leave unjoined", "n", "n=", false,
                 false},
            Axis{"relax_stretch", "relax-stretch", {"1.5"},
                 "relaxed: how much longer an unjoined neighbour's path to the new vertex may be (>= 1)", "s", "s=",
                 false, false}),
        "relaxed", contractionCost}},
      {"greedy_spanner",
       {{{"stretch", "greedy-stretches", {"1.5", "2", "3"}, "greedy_spanner: stretch factors t", "t", std::nullopt,
          true, false}},
        "greedy spanner"}},
      {"spars2",
       {{{"sparse_delta", "spars2-deltas", {"0.25", "0.15"},
          "spars2: sparse delta fractions (visibility range; smaller: more vertices, shorter paths, far longer runs)",
          "delta", std::nullopt, true, false},
         {"max_failures", "spars2-max-failures", {"1000"},
          "spars2: stop after this many samples in a row add nothing", std::nullopt, std::nullopt, false, false},
         {"max_seconds", "spars2-max-seconds", {},
          "spars2: also stop after this long (in mazes such as cubicles the failure budget can take hours; a roadmap "
          "stopped by time depends on the machine, and its job file says so)",
          std::nullopt, std::nullopt, false, false}},
        "SPARS2",
        // Checks per sample times samples, which grow as delta^-3 (fitted
        // on easy, results/README.md).
        [](const Settings& s, const CostInputs&) {
          return 1300.0 * number(s, "max_failures") * 4 * std::pow(0.25 / number(s, "sparse_delta"), 3);
        }}},
  };
  return all;
}

}  // namespace

const BatchMethod& batchMethod(const Method& m) {
  static const BatchMethod kAtDefaults;
  const auto it = entries().find(m.name());
  return it != entries().end() ? it->second : kAtDefaults;
}

std::string seriesOf(const Settings& s) {
  const Method& m = s.method();
  const BatchMethod& b = batchMethod(m);
  std::string out = b.series.empty() ? m.name() : b.series;
  for (const Axis& a : b.sweep) {
    if (a.along || !a.series) continue;
    const auto value = m.text(s, a.param);
    if (!value || (a.omit_default && value == m.text(m.defaults(), a.param))) continue;
    out += " " + *a.series + *value;
  }
  return out;
}

double alongOf(const Settings& s) {
  for (const Axis& a : batchMethod(s.method()).sweep)
    if (a.along) return number(s, a.param);
  return 0.0;
}

double costOf(const Settings& s, const CostInputs& in) {
  const auto& cost = batchMethod(s.method()).cost;
  return cost ? cost(s, in) : 0.0;
}

std::optional<PaperRsecPoint> paperRsecPoint(const Settings& s) {
  const Method& m = s.method();
  if (m.name() != "rsec") return std::nullopt;
  const std::string heuristic = *m.text(s, "heuristic");
  if (seriesOf(s) != "RSEC " + heuristic) return std::nullopt;
  return PaperRsecPoint{heuristic, number(s, "drift")};
}

std::optional<double> paperSpannerK(const Settings& s) {
  if (s.method().name() != "spanner") return std::nullopt;
  return number(s, "k");
}

}  // namespace rsec::app
