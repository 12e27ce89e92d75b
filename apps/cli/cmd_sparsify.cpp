// rsec sparsify IN -o OUT: any registered method (rsec/sparsify/registry.h) on a
// stored roadmap. Its options are the methods' declared parameters.
// rsec repair ORIGINAL SPARSE -o OUT: the global stretch repair alone, on a
// roadmap RSEC already contracted: what `sparsify --repair-stretch` gives,
// without contracting again.
#include <cstdio>
#include <map>
#include <memory>

#include "common/commands.h"
#include "common/console.h"
#include "common/json_records.h"
#include "common/repair.h"
#include "common/roadmap_files.h"
#include "rsec/sparsify/registry.h"
#include "rsec/core/contraction/attempt_profile.h"
#include "rsec/core/base/settings_error.h"
#include "rsec/core/base/stopwatch.h"
#include "rsec/core/contraction/stretch_repair.h"
#include "rsec/io/atomic_file.h"
#include "rsec/parallel/tbb_executor.h"

namespace rsec::app {

namespace {

using sparsify::Method;
using sparsify::Settings;

struct Options {
  std::string input, output, method = "rsec";
  std::optional<std::string> scenario, profile;
  std::map<std::string, std::string> given;  // option spelling -> its text, as given
  bool quiet = false;
};

// A run's or a stage's figures, a line per group.
void printFigures(const sparsify::Figures& f) {
  for (const auto& line : f.lines()) std::printf("  %s\n", line.c_str());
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
            const sparsify::BasicResult<G>& out, int threads) {
  const auto after = summarize(out.roadmap);
  std::printf("sparsified %s with %s: |V| %zu -> %zu, |E| %zu -> %zu, compression %.2f, %.2f s, threads %d -> %s\n",
              o.input.c_str(), described(settings).c_str(), before.vertices, after.vertices, before.edges, after.edges,
              size_before / roadmapSize(out.roadmap), out.seconds, threads, o.output.c_str());
  if (out.facts.contains("spanner_edges"))
    std::printf("  spanner stage: |E| %zu -> %zu\n", before.edges, out.facts["spanner_edges"].template get<std::size_t>());
  printFigures(out.stats);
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

// The parameter `option` spells for the method; SettingsError naming the
// methods that take it, and the method's own spelling of the name, otherwise.
const Method::ParamInfo& paramSpelt(const Method& method, const std::string& option) {
  for (const auto& p : method.params())
    if (p.option == option) return p;
  std::string takers, name, own;
  for (const Method& m : sparsify::methods())
    for (const auto& p : m.params())
      if (p.option == option) takers += (takers.empty() ? "" : ", ") + m.name(), name = p.name;
  for (const auto& p : method.params())
    if (p.name == name) own = "; its " + name + " is " + p.option;
  throw SettingsError(option + ": taken by " + takers + ", not by the " + method.name() + " method" + own);
}

int sparsify(const Options& o) {
  const auto outputs = o.profile ? std::vector{o.output, *o.profile} : std::vector{o.output};
  checkOutputs(outputs, {o.input});
  const Method& method = sparsify::methodNamed(o.method);
  Settings settings = method.defaults();
  for (const auto& [option, text] : o.given) method.set(settings, paramSpelt(method, option).name, text);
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
  const Stopwatch clock;
  const auto out = repairStored(original, o.original, std::move(sparse), o.sparse, scenario, executor, o.stretch,
                                o.queries, progress.fn());
  progress.finish();
  saveRoadmap(o.output, out.stored.roadmap, out.stored.info);
  const double size = roadmapSize(original.roadmap);
  std::printf("repaired %s to stretch %g against %s: |V| %zu, |E| %zu, compression %.2f (%.2f before), %.2f s -> %s\n",
              o.sparse.c_str(), o.stretch, o.original.c_str(), out.stored.roadmap.vertexCount(),
              out.stored.roadmap.edgeCount(), size / roadmapSize(out.stored.roadmap), size / size_before,
              clock.seconds(), o.output.c_str());
  printFigures(out.stats);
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

// One option per spelling any method declares, in a group per set of
// methods that take it (the contracting methods' drift, the spanner's k):
// typed, with its range and each taker's default in the help. A spelling
// means one thing: the methods that share it share its help
// (tests/sparsify/method_test.cpp holds the registry to that).
void addParameterOptions(CLI::App& cmd, const std::shared_ptr<Options>& o) {
  struct Spelling {
    const Method::ParamInfo* param;
    std::map<std::string, std::vector<std::string>> defaults;  // default -> its takers
    std::string group;                                          // the takers' names
    std::size_t takers = 0;
  };
  std::vector<std::string> order;
  std::map<std::string, Spelling> by_option;
  for (const Method& m : sparsify::methods())
    for (const auto& p : m.params()) {
      auto [it, added] = by_option.try_emplace(p.option, Spelling{&p, {}, {}});
      if (added) order.push_back(p.option);
      if (const auto value = m.text(m.defaults(), p.name)) it->second.defaults[*value].push_back(m.name());
      it->second.group += (it->second.group.empty() ? "" : ", ") + m.name();
      ++it->second.takers;
    }
  std::map<std::string, CLI::Option_group*> groups;
  for (const auto& option : order) {
    const auto& [p, defaults, group, takers] = by_option[option];
    auto*& g = groups[group];
    if (!g) g = cmd.add_option_group("Options of " + group);
    std::string help = p->help + (p->range.bounded() ? "; " + p->range.text() : "");
    if (defaults.size() == 1 && defaults.begin()->second.size() == takers)  // one default for all
      help += " [default: " + defaults.begin()->first + "]";
    else if (!defaults.empty()) {
      std::string who;
      for (const auto& [value, takers] : defaults)
        for (const auto& t : takers) who += (who.empty() ? "" : ", ") + t + " " + value;
      help += " [default: " + who + "]";
    }
    auto* opt = g->add_option_function<std::string>(
        option + (p->short_option.empty() ? "" : "," + p->short_option),
        [o, option](const std::string& v) { o->given[option] = v; }, help);
    opt->type_name(p->type_name);
    if (!p->choices.empty()) opt->check(CLI::IsMember(p->choices));
  }
}

}  // namespace

void addSparsifyCommand(CLI::App& app, Run& run) {
  auto o = std::make_shared<Options>();
  std::string methods_help = "The method, and the output's generator attribute:";
  for (const Method& m : sparsify::methods()) methods_help += " " + m.name() + " (" + m.summary() + ");";
  methods_help.back() = '.';
  methods_help += " Each group of options below is taken by the methods it names; another method refuses them";
  auto* cmd = app.add_subcommand("sparsify", "Sparsify a stored roadmap with RSEC, a spanner baseline or a variant");
  cmd->add_option("input", o->input, "Input roadmap (.h5)")->required();
  cmd->add_option("--output,-o", o->output, "Output roadmap (.h5), keeping provenance")->required();
  cmd->add_option("--scenario,-s", o->scenario, "Scenario (default: the one the input names)");
  cmd->add_option("--method,-m", o->method, methods_help)->capture_default_str()->check(CLI::IsMember(sparsify::methodNames()));
  addParameterOptions(*cmd, o);
  refuseRenamed(*cmd, "--k", "the spanner's k is --spanner-k (--k is PRM*'s neighbour count, in generate and batch)");
  refuseRenamed(*cmd, "--stretch", "greedy_spanner's stretch is --greedy-stretch, spars2's --spars2-stretch");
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
