// The sparsification methods, one MethodSpec each (method.h). Their order is
// the help's and the batch's.
#include <algorithm>
#include <cmath>

#include "method.h"
#include "rsec/core/greedy_spanner.h"
#include "rsec/core/hybrid.h"
#include "rsec/core/spanner.h"
#include "rsec/core/spars2.h"

namespace rsec::app {

namespace {

// RSEC's parameters, shared by every method that runs its loop (S derives
// from RsecSettings).
template <typename S>
std::vector<ParamOf<S>> contractionParams() {
  std::vector<ParamOf<S>> p;
  p.push_back(param<S, &RsecSettings::drift>(
                  "drift", "Drift bound as a share of the workspace bounding-box diagonal (the paper's tables: 0.01 "
                           "... 0.16, see results/README.md)")
                  .shortOption("-d"));
  p.push_back(param<S, &RsecSettings::order>(
      "heuristic", "Edge order (the paper's heuristic): " + edgeOrderChoices()));
  p.push_back(param<S, &RsecSettings::point>("point", "Contraction point: " + contractionPointChoices()));
  p.push_back(param<S, &RsecSettings::reinsert>(
      "reinsert", "When a failed edge is tried again. paper: whenever a contraction changes an end's neighbours "
                  "(the paper's rule); changed: when the neighbour whose motion refused it is contracted away, and "
                  "besides for --redraws retries with a new random point; off: never"));
  p.push_back(param<S, &RsecSettings::redraws>(
                  "redraws", "--reinsert changed: retries an edge gets while what refused it stands (each draws a "
                             "new random point; none with a midpoint or endpoint contraction point)")
                  .recordedWhen([](const S& s) { return s.reinsert == Reinsertion::Changed; }));
  p.push_back(param<S, &RsecSettings::seed>("seed", "Seed of the random contraction points"));
  p.push_back(param<S, &RsecSettings::max_stretch>(
      "max_stretch", "Stretch guard: a contraction is accepted only if every two of the new vertex's neighbours a "
                     "and b are then joined by a path of at most this times |ab| (their straight-line distance), or "
                     "no longer than before when they already were not (>= 1; default: no guard)"));
  p.push_back(param<S, &RsecSettings::repair_stretch>(
      "repair_stretch", "A global stretch bound as a final stage: afterwards every two remaining vertices are "
                        "joined within this times their distance through the original roadmap, by their direct "
                        "motion when valid, else by original vertices brought back along that path (>= 1; default: "
                        "none)"));
  p.push_back(param<S, &RsecSettings::repair_queries>(
      "repair_queries", "With repair_stretch: this many training queries (random pairs from the seed, a stream "
                        "independent of the evaluation's queries) are held to the same bound afterwards, each beyond "
                        "it getting its original path's vertices back (short queries, which vertex pairs do not "
                        "bound; default: 0)")
                  .recordedWhen([](const S& s) { return s.repair_queries > 0; }));
  p.push_back(param<S, &RsecSettings::target_compression>("target_compression",
                                                           "Stop once this compression factor is reached"));
  p.push_back(param<S, &RsecSettings::max_seconds>("max_seconds", "Stop after this many seconds"));
  p.push_back(param<S, &RsecSettings::window>(
      "window", "Attempts evaluated ahead of the commit (default: 8 per thread, 1 with one thread); any size gives "
                "the same roadmap",
      false));
  p.push_back(param<S, &RsecSettings::certificates>(
      "certificates", "Safety certificates: skip motion states that a known clearance proves valid (the same "
                      "answers, fewer collision checks). auto: on where a distance query is cheap enough",
      false));
  return p;
}

template <typename S>
std::vector<ParamOf<S>> operator+(std::vector<ParamOf<S>> a, std::vector<ParamOf<S>> b) {
  a.insert(a.end(), std::make_move_iterator(b.begin()), std::make_move_iterator(b.end()));
  return a;
}

// The batch sweep of every contracting method: each edge order at each drift
// bound, with the guard and the re-insertion rule when given.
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

// An RSEC job costs about five PRM* builds at large drift, at any k (its
// time grows as |E| at PRM*'s k and at k = 110, perf/cost_curve.sh; fitted
// on the dense batch's job times, run alone), and less at small drift,
// where fewer contractions pass: its time rises about linearly to d = 0.05
// and then flattens (the job files of the normal and dense batches).
template <typename S>
double contractionCost(const S& s, const CostInputs& in) {
  constexpr double kBuilds = 5;
  return kBuilds * in.generate_checks * std::clamp(s.drift / 0.05, 0.1, 1.0);
}

// The loop's figures as a job file counts them.
template <class G>
BasicSparsified<G> contracted(G g, const RsecStats& st) {
  BasicSparsified<G> out{std::move(g)};
  out.rsec = st;
  out.counters = {{"attempts", st.attempts},
                  {"contractions", st.contractions},
                  {"relaxed_contractions", st.relaxed_contractions},
                  {"unjoined_neighbors", st.unjoined_neighbors},
                  {"relax_refusals", st.relax_refusals},
                  {"stretch_refusals", st.stretch_refusals}};
  if (st.repair.passes)
    out.counters["repair"] = {{"pairs", st.repair.pairs},
                              {"violations", st.repair.violations},
                              {"direct_edges", st.repair.direct_edges},
                              {"restored_vertices", st.repair.restored_vertices},
                              {"restored_edges", st.repair.restored_edges},
                              {"unrepaired", st.repair.unrepaired},
                              {"passes", st.repair.passes},
                              {"query_violations", st.repair.query_violations},
                              {"queries_repaired", st.repair.queries_repaired},
                              {"queries_unrepaired", st.repair.queries_unrepaired},
                              {"seconds", st.repair.seconds}};
  out.collision_checks = st.collision_checks, out.distance_queries = st.distance_queries;
  return out;
}

// RSEC and relaxed RSEC (its settings decide), in the scenario's kind.
template <typename S, class Sc>
BasicSparsified<typename Sc::Roadmap> runRsec(const S& s, typename Sc::Roadmap g, const BasicRunContext<Sc>& c) {
  BasicRsec<Sc> rsec(c.scenario, s, c.executor);
  auto sparse = rsec.run(std::move(g), c.progress, c.observe);
  return contracted(std::move(sparse), rsec.stats());
}

template <class Sc>
BasicSparsified<typename Sc::Roadmap> runSpanner(const SpannerSettings& s, typename Sc::Roadmap g,
                                                 const BasicRunContext<Sc>&) {
  return {baswanaSenSpanner(g, s)};
}

template <class Sc>
BasicSparsified<typename Sc::Roadmap> runGreedySpanner(const GreedySpannerSettings& s, typename Sc::Roadmap g,
                                                       const BasicRunContext<Sc>&) {
  return {greedySpanner(g, s)};
}

// Beyond ceil(|V|/2) a larger k promises no more (spanner.h).
std::string kClampNote(unsigned k, const RoadmapGraph& input) {
  const unsigned used = effectiveSpannerK(k, input.vertexCount());
  if (used >= k) return {};
  return "k " + std::to_string(k) + " is clamped to " + std::to_string(used) +
         " (= ceil(|V|/2)): from there on the stretch bound 2k-1 promises no more than a minimum spanning forest does";
}

std::vector<Method> makeRegistry() {
  std::vector<Method> all;
  all.emplace_back(MethodSpec<RsecSettings>{
      .name = "rsec",
      .summary = "edge contraction (the paper's Algorithm 3)",
      .vertices = VertexKind::Contracts,
      .params = contractionParams<RsecSettings>(),
      .run = runRsec<RsecSettings, Scenario>,
      .run_joint = runRsec<RsecSettings, RobotScenario>,
      .sweep = contractionSweep(),
      .series = "RSEC",
      .cost = contractionCost<RsecSettings>});
  all.emplace_back(MethodSpec<SpannerSettings>{
      .name = "spanner",
      .summary = "the SPANNER baseline: Baswana-Sen (2k-1)-spanner, every vertex kept",
      .vertices = VertexKind::Keeps,
      .params = {param<SpannerSettings, &SpannerSettings::k>(
                     "k", "Stretch parameter k >= 1 (stretch 2k-1; k = 1 keeps every edge)")
                     .spelledOnTheCommandLine("spanner-k"),
                 param<SpannerSettings, &SpannerSettings::seed>("seed", "Seed of the cluster sampling")},
      .run = runSpanner<Scenario>,
      .run_joint = runSpanner<RobotScenario>,
      .sweep = {{"k", "spanner-k", {"1", "2", "3", "4", "6", "8", "12", "16", "24"}, "SPANNER k values (stretch 2k-1)",
                 "k", std::nullopt, true, false}},
      .series = "SPANNER",
      .note = [](const SpannerSettings& s, const RoadmapGraph& input) { return kClampNote(s.k, input); }});
  all.emplace_back(MethodSpec<HybridSettings>{
      .name = "hybrid",
      .summary = "the spanner with --hybrid-k, then rsec on its output (the paper's Section V)",
      .vertices = VertexKind::Contracts,
      .params = contractionParams<HybridSettings>() +
                std::vector{param<HybridSettings, &HybridSettings::spanner_k>(
                    "spanner_k", "The spanner stage's k (stretch 2k-1); its seed is --seed")
                                .spelledOnTheCommandLine("hybrid-k")},
      .run = [](const HybridSettings& s, Roadmap g, const RunContext& c) {
        Hybrid hybrid(c.scenario, s, c.executor);
        Roadmap sparse = hybrid.run(g, c.progress, c.observe);
        Sparsified out = contracted(std::move(sparse), hybrid.stats());
        out.facts["spanner_edges"] = hybrid.spannerEdges();
        return out;
      },
      .sweep = [] {
        auto axes = contractionSweep();
        axes.insert(axes.begin(), Axis{"spanner_k", "hybrid-k", {"2"}, "hybrid: the spanner's k before RSEC", "k",
                                       "k=", false, false});
        return axes;
      }(),
      .series = "hybrid",
      .note = [](const HybridSettings& s, const RoadmapGraph& input) { return kClampNote(s.spanner_k, input); },
      .cost = contractionCost<HybridSettings>});
  all.emplace_back(MethodSpec<RelaxedSettings>{
      .name = "relaxed",
      .summary = "rsec whose contractions may leave up to --relax blocked neighbours unjoined",
      .vertices = VertexKind::Contracts,
      .params = contractionParams<RelaxedSettings>() +
                std::vector{param<RelaxedSettings, &RsecSettings::relax>(
                                "relax", "A contraction may leave up to this many neighbours of u and v unjoined to "
                                         "the new vertex (when its motion is blocked), if each still reaches it "
                                         "within --relax-stretch of its old distance"),
                            param<RelaxedSettings, &RsecSettings::relax_stretch>(
                                "relax_stretch", "How much longer an unjoined neighbour's shortest path to the new "
                                                 "vertex may be than its old one to u or v (>= 1)")},
      .run = runRsec<RelaxedSettings, Scenario>,
      .run_joint = runRsec<RelaxedSettings, RobotScenario>,
      .sweep = [] {
        auto axes = contractionSweep();
        axes.insert(axes.begin(), {{"relax", "relax", {"2"}, "relaxed: neighbours a contraction may leave unjoined",
                                    "n", "n=", false, false},
                                   {"relax_stretch", "relax-stretch", {"1.5"},
                                    "relaxed: how much longer an unjoined neighbour's path to the new vertex may be "
                                    "(>= 1)",
                                    "s", "s=", false, false}});
        return axes;
      }(),
      .series = "relaxed",
      .cost = contractionCost<RelaxedSettings>});
  all.emplace_back(MethodSpec<GreedySpannerSettings>{
      .name = "greedy_spanner",
      .summary = "the greedy t-spanner: edges by weight, each kept unless a path within t times it exists",
      .vertices = VertexKind::Keeps,
      .params = {param<GreedySpannerSettings, &GreedySpannerSettings::stretch>("stretch", "Stretch t >= 1")},
      .run = runGreedySpanner<Scenario>,
      .run_joint = runGreedySpanner<RobotScenario>,
      .sweep = {{"stretch", "greedy-stretches", {"1.5", "2", "3"}, "greedy_spanner: stretch factors t", "t",
                 std::nullopt, true, false}},
      .series = "greedy spanner"});
  all.emplace_back(MethodSpec<Spars2Settings>{
      .name = "spars2",
      .summary = "OMPL's SPARStwo on the scenario (reads only the input's scenario and size)",
      .vertices = VertexKind::Makes,
      .params = {param<Spars2Settings, &Spars2Settings::stretch>("stretch", "Stretch factor t > 1"),
                 param<Spars2Settings, &Spars2Settings::sparse_delta>(
                     "sparse_delta", "Visibility range, a share of the space's maximum extent (OMPL's default)"),
                 param<Spars2Settings, &Spars2Settings::dense_delta>(
                     "dense_delta", "Interface range, a share of the maximum extent (OMPL's default)"),
                 param<Spars2Settings, &Spars2Settings::max_failures>(
                     "max_failures", "Stop after this many samples in a row add nothing (the deterministic stop)"),
                 param<Spars2Settings, &Spars2Settings::max_seconds>(
                     "max_seconds", "Also stop after this many seconds (the roadmap then depends on timing)"),
                 param<Spars2Settings, &Spars2Settings::seed>("seed", "OMPL's seed (1 ... 2^32 - 1)")},
      .run = [](const Spars2Settings& s, Roadmap, const RunContext& c) {
        Spars2Stats stats;
        Sparsified out;
        out.roadmap = spars2Roadmap(c.scenario, s, &stats, c.progress);
        out.counters = {{"spars2_samples", stats.iterations}, {"spars2_stopped_by_time", stats.stopped_by_time}};
        out.collision_checks = stats.collision_checks;
        return out;
      },
      .sweep = {{"sparse_delta", "spars2-deltas", {"0.25", "0.15"},
                 "spars2: sparse delta fractions (visibility range; smaller: more vertices, shorter paths, far "
                 "longer runs)",
                 "delta", std::nullopt, true, false},
                {"max_failures", "spars2-max-failures", {"1000"},
                 "spars2: stop after this many samples in a row add nothing", std::nullopt, std::nullopt, false, false},
                {"max_seconds", "spars2-max-seconds", {},
                 "spars2: also stop after this long (in mazes such as cubicles the failure budget can take hours; a "
                 "roadmap stopped by time depends on the machine, and its job file says so)",
                 std::nullopt, std::nullopt, false, false}},
      .series = "SPARS2",
      // Checks per sample times samples, which grow as delta^-3 (fitted on
      // easy, results/README.md).
      .cost = [](const Spars2Settings& s, const CostInputs&) {
        return 1300.0 * s.max_failures * 4 * std::pow(0.25 / s.sparse_delta, 3);
      }});
  return all;
}

}  // namespace

const std::vector<Method>& methods() {
  static const std::vector<Method> registry = makeRegistry();
  return registry;
}

}  // namespace rsec::app
