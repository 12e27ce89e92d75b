// rsec sparsify IN -o OUT: any registered method (methods/method.h) on a
// stored roadmap. Its options are the methods' declared parameters.
// rsec repair ORIGINAL SPARSE -o OUT: the global stretch repair alone, on a
// roadmap RSEC already contracted: what `sparsify --repair-stretch` gives,
// without contracting again.
#include <cstdio>
#include <map>
#include <memory>
#include <set>

#include "common/commands.h"
#include "common/console.h"
#include "common/json_records.h"
#include "common/repair.h"
#include "common/roadmap_files.h"
#include "methods/method.h"
#include "rsec/core/attempt_profile.h"
#include "rsec/core/settings_error.h"
#include "rsec/core/spanner.h"
#include "rsec/core/stopwatch.h"
#include "rsec/io/atomic_file.h"
#include "rsec/parallel/tbb_executor.h"

namespace rsec::app {

namespace {

struct Options {
  std::string input, output, method = "rsec";
  std::optional<std::string> scenario, profile;
  std::map<std::string, std::string> given;      // parameter -> its text, as given
  std::map<std::string, std::string> option_of;  // parameter -> its option
  bool quiet = false;
};

void printRepairStats(const StretchRepairStats& r) {
  if (r.passes)
    std::printf("  stretch repair: %zu of %zu vertex pairs beyond the bound; %zu direct motions, %zu original vertices "
                "and %zu edges brought back; %zu pairs left beyond it; %u passes, %.2f s\n",
                r.violations, r.pairs, r.direct_edges, r.restored_vertices, r.restored_edges, r.unrepaired, r.passes,
                r.seconds);
  if (r.query_violations || r.queries_repaired)
    std::printf("  training queries: %zu beyond the bound after the pairs, %zu mended by their original paths, %zu left "
                "beyond it\n",
                r.query_violations, r.queries_repaired, r.queries_unrepaired);
}

void printRsecStats(const RsecStats& st) {
  const auto n = [](std::uint64_t x) { return static_cast<unsigned long long>(x); };
  std::printf("  %llu attempts, %llu contractions, %llu reinsertions, %llu local-planner calls (%llu skipped), "
              "%llu collision checks, %llu distance queries%s\n",
              n(st.attempts), n(st.contractions), n(st.reinsertions), n(st.local_planner_calls),
              n(st.checks.motions_skipped), n(st.collision_checks), n(st.distance_queries),
              st.stopped_early ? ", stopped early" : "");
  std::printf("  attempts failed: %llu drift (%llu ancestor scans), %llu point in collision, %llu motion (%llu by the "
              "screen); %llu point clearances; %llu speculative evaluations thrown away (%llu motions)\n",
              n(st.checks.drift_failures), n(st.checks.drift_scans), n(st.checks.point_failures),
              n(st.checks.motion_failures), n(st.checks.screen_refutations), n(st.checks.point_clearances),
              n(st.wasted_evaluations), n(st.wasted_motion_checks));
  if (st.relaxed_contractions || st.relax_refusals)
    std::printf("  relaxed: %llu contractions left %llu neighbours unjoined; %llu refused (a detour too long)\n",
                n(st.relaxed_contractions), n(st.unjoined_neighbors), n(st.relax_refusals));
  if (st.stretch_refusals) std::printf("  stretch guard: %llu contractions refused\n", n(st.stretch_refusals));
  printRepairStats(st.repair);
}

// The method and its recorded settings, for the summary line.
std::string described(const Settings& s) {
  std::string out;
  const nlohmann::json recorded = s.method().toJson(s);
  for (const auto& [key, value] : recorded.items())
    if (key != "method") out += (out.empty() ? "" : ", ") + key + " " + (value.is_string() ? value.get<std::string>() : value.dump());
  return s.method().name() + " (" + out + ")";
}

// The summary line and the method's figures.
template <class G>
void report(const Options& o, const Settings& settings, const RoadmapSummary& before, double size_before,
            const BasicSparsified<G>& out, int threads) {
  const auto after = summarize(out.roadmap);
  std::printf("sparsified %s with %s: |V| %zu -> %zu, |E| %zu -> %zu, compression %.2f, %.2f s, threads %d -> %s\n",
              o.input.c_str(), described(settings).c_str(), before.vertices, after.vertices, before.edges, after.edges,
              size_before / roadmapSize(out.roadmap), out.seconds, threads, o.output.c_str());
  if (out.facts.contains("spanner_edges"))
    std::printf("  spanner stage: |E| %zu -> %zu\n", before.edges, out.facts["spanner_edges"].template get<std::size_t>());
  if (out.rsec) printRsecStats(*out.rsec);
  for (const auto& [key, value] : out.counters.items())
    if (!out.rsec) std::printf("  %s: %s\n", key.c_str(), value.dump().c_str());
}

// The method on the file's roadmap, in its scenario's kind.
template <class Sc>
int sparsifyIn(const Options& o, const Method& method, const Settings& settings, const Sc& scenario,
               BasicStoredRoadmap<typename Sc::Roadmap> stored) {
  if (const std::string note = method.note(settings, stored.roadmap); !note.empty())
    std::fprintf(stderr, "rsec sparsify: note: %s\n", note.c_str());
  const TbbExecutor executor;
  ProgressPrinter progress(o.quiet);
  const auto before = summarize(stored.roadmap);
  const double size_before = roadmapSize(stored.roadmap);
  AttemptProfile profile;
  const BasicAttemptObserver<typename Sc::Roadmap> observe = [&](const auto& g, const AttemptRecord& a) {
    profile.record(g, a);
  };
  const auto out = method.run(settings, std::move(stored.roadmap),
                              {scenario, executor, progress.fn(), o.profile ? observe : decltype(observe)()});
  progress.finish();
  saveRoadmap(o.output, out.roadmap,
              sparsifiedInfo(o.input, stored.info, before.vertices, before.edges, scenario, settings, out.facts));
  if (o.profile) writeFileAtomically(*o.profile, toJson(profile, out.roadmap).dump(2) + "\n");
  report(o, settings, before, size_before, out, executor.concurrency());
  return 0;
}

int sparsify(const Options& o) {
  const auto outputs = o.profile ? std::vector{o.output, *o.profile} : std::vector{o.output};
  checkOutputs(outputs, {o.input});
  const Method& method = methodNamed(o.method);
  Settings settings = method.defaults();
  for (const auto& [name, text] : o.given) {
    if (!method.has(name)) {
      std::string takers;
      for (const Method& m : methods())
        if (m.has(name)) takers += (takers.empty() ? "" : ", ") + m.name();
      throw SettingsError(o.option_of.at(name) + ": taken by " + takers + ", not by the " + method.name() + " method");
    }
    method.set(settings, name, text);
  }
  method.validate(settings);  // before the input is read
  if (loadRoadmapHeader(o.input).isRobot()) method.requireKind<RobotScenario>();  // before the scenario loads
  return withStoredRoadmap(o.input, o.scenario, [&](const auto& scenario, auto stored) {
    checkOutputs(outputs, scenario.files);
    return sparsifyIn(o, method, settings, scenario, std::move(stored));
  });
}

struct RepairOptions {
  std::string original, sparse, output;
  std::optional<std::string> scenario;
  double stretch = 1.5;
  std::size_t queries = 0;
  bool quiet = false;
};

template <class Sc>
int repairIn(const RepairOptions& o, const Sc& scenario, BasicStoredRoadmap<typename Sc::Roadmap> sparse) {
  const auto original = loadStoredRoadmap(o.original, scenario);
  const TbbExecutor executor;
  ProgressPrinter progress(o.quiet);
  const double size_before = roadmapSize(sparse.roadmap);
  const auto out = repairStored(original, o.original, std::move(sparse), o.sparse, scenario, executor, o.stretch,
                                o.queries, progress.fn());
  progress.finish();
  saveRoadmap(o.output, out.stored.roadmap, out.stored.info);
  const double size = roadmapSize(original.roadmap);
  std::printf("repaired %s to stretch %g against %s: |V| %zu, |E| %zu, compression %.2f (%.2f before), %.2f s -> %s\n",
              o.sparse.c_str(), o.stretch, o.original.c_str(), out.stored.roadmap.vertexCount(),
              out.stored.roadmap.edgeCount(), size / roadmapSize(out.stored.roadmap), size / size_before,
              out.stats.seconds, o.output.c_str());
  printRepairStats(out.stats);
  return 0;
}

int repair(const RepairOptions& o) {
  checkOutputs({o.output}, {o.original, o.sparse});
  StretchRepairSettings{.stretch = o.stretch}.validate();  // before the inputs are read
  return withStoredRoadmap(o.sparse, o.scenario, [&](const auto& scenario, auto sparse) {
    checkOutputs({o.output}, scenario.files);
    return repairIn(o, scenario, std::move(sparse));
  });
}

// One option per parameter name any method declares. Its help says which
// methods take it; where their help texts differ, each is given.
void addParameterOptions(CLI::App& cmd, const std::shared_ptr<Options>& o) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<std::pair<const Method*, const Method::ParamInfo*>>> by_name;
  for (const Method& m : methods())
    for (const auto& p : m.params()) {
      if (!by_name.contains(p.name)) order.push_back(p.name);
      by_name[p.name].emplace_back(&m, &p);
    }
  for (const auto& name : order) {
    std::map<std::string, std::vector<std::string>> help_of;  // help -> methods (with their defaults)
    std::set<std::vector<std::string>> choices;
    std::string short_option;
    for (const auto& [m, p] : by_name[name]) {
      if (!p->short_option.empty()) short_option = "," + p->short_option;
      const auto value = m->text(m->defaults(), name);
      help_of[p->help].push_back(m->name() + (value ? " " + *value : ""));
      if (!p->choices.empty()) choices.insert(p->choices);
    }
    std::string help;
    for (const auto& [text, users] : help_of) {
      std::string who;
      for (const auto& u : users) who += (who.empty() ? "" : ", ") + u;
      help += (help.empty() ? "" : "; ") + text + " [default: " + who + "]";
    }
    const std::string& option = by_name[name].front().second->option;
    o->option_of[name] = option;
    auto* opt = cmd.add_option_function<std::string>(option + short_option,
                                                     [o, name](const std::string& v) { o->given[name] = v; }, help);
    opt->type_name(by_name[name].front().second->type_name);
    if (choices.size() == 1) opt->check(CLI::IsMember(*choices.begin()));
  }
}

}  // namespace

void addSparsifyCommand(CLI::App& app, Run& run) {
  auto o = std::make_shared<Options>();
  std::string methods_help = "The method, and the output's generator attribute:";
  for (const Method& m : methods()) methods_help += " " + m.name() + " (" + m.summary() + ");";
  methods_help.back() = '.';
  methods_help += " Each option below names the methods that take it; another method refuses it";
  auto* cmd = app.add_subcommand("sparsify", "Sparsify a stored roadmap with RSEC, a spanner baseline or a variant");
  cmd->add_option("input", o->input, "Input roadmap (.h5)")->required();
  cmd->add_option("--output,-o", o->output, "Output roadmap (.h5), keeping provenance")->required();
  cmd->add_option("--scenario,-s", o->scenario, "Scenario (default: the one the input names)");
  cmd->add_option("--method,-m", o->method, methods_help)->capture_default_str()->check(CLI::IsMember(methodNames()));
  addParameterOptions(*cmd, o);
  refuseRenamed(*cmd, "--k", "the spanner's k is --spanner-k (--k is PRM*'s neighbour count, in generate and batch)");
  cmd->add_option("--profile", o->profile,
                  "Contracting methods: write where the attempts went as JSON here: attempts and contractions by try "
                  "number; attempts, collision checks, distance queries and seconds by outcome (exact at --threads "
                  "1); what changed before an edge that had failed was contracted");
  cmd->add_flag("--quiet,-q", o->quiet, "No progress output");
  cmd->callback([&run, o] { run = [o] { return sparsify(*o); }; });
}

void addRepairCommand(CLI::App& app, Run& run) {
  auto o = std::make_shared<RepairOptions>();
  auto* cmd = app.add_subcommand(
      "repair",
      "The global stretch repair alone (as sparsify --repair-stretch runs it after contracting) on a roadmap rsec or "
      "relaxed contracted without it: every pair of remaining vertices joined within the stretch times their distance "
      "through the original, by a direct motion or the original's vertices brought back. The same roadmap as "
      "sparsify --repair-stretch with the same settings, in seconds instead of a contraction's time, so bounds can be "
      "tried on one contraction");
  cmd->add_option("original", o->original, "The original roadmap the sparse one was contracted from (.h5)")->required();
  cmd->add_option("sparse", o->sparse, "The contracted roadmap (.h5; generator rsec or relaxed, not repaired)")->required();
  cmd->add_option("--output,-o", o->output, "Output roadmap (.h5): the sparse one's provenance, with repair_stretch")
      ->required();
  cmd->add_option("--scenario,-s", o->scenario, "Scenario (default: the one the roadmap names)");
  cmd->add_option("--repair-stretch,-t", o->stretch, "The bound T (>= 1)")->capture_default_str();
  cmd->add_option("--repair-queries", o->queries,
                  "Training queries (drawn from the sparse roadmap's seed, never the evaluation's) held to T too")
      ->capture_default_str();
  cmd->add_flag("--quiet,-q", o->quiet, "No progress output");
  cmd->callback([&run, o] { run = [o] { return repair(*o); }; });
}

}  // namespace rsec::app
