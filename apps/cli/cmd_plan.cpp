// rsec plan: answer queries with a stored roadmap, as OMPL's PRM answers
// them (each end joined to its k nearest vertices whose motion is valid, and
// the goal to the start as well when it is among them; A* over the
// roadmap), optionally simplified by OMPL's PathSimplifier. With --lazy, in
// another scene of the robot, checking only what the paths use, in the style
// of LazyPRM (the revalidated roadmap's paths), with RRTConnect as a
// fallback when asked.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/commands.h"
#include "common/json_records.h"
#include "common/query_ends.h"
#include "common/roadmap_files.h"
#include "common/state_values.h"
#include "rsec/core/evaluation/evaluation.h"
#include "rsec/core/ompl/path_simplifier.h"
#include "rsec/core/ompl/rrt_connect.h"
#include "rsec/core/revalidation/lazy_querier.h"
#include "rsec/core/base/settings_error.h"
#include "rsec/core/base/stopwatch.h"
#include "rsec/io/atomic_file.h"
#include "rsec/io/errors.h"
#include "rsec/io/read_file.h"
#include "rsec/io/robot_cell.h"
#include "rsec/parallel/tbb_executor.h"

namespace rsec::app {

namespace {

struct Options {
  std::string roadmap;
  std::optional<std::string> scenario, scene, start, goal, query_file, request, output, json;
  bool simplify = false, lazy = false;
  std::optional<std::string> fallback;  // rrtconnect
  double fallback_seconds = 5;
  std::uint64_t seed = 1;
  CertificateMode certificates = CertificateMode::Auto;
};

// A state as the numbers OMPL's PathGeometric::printAsMatrix prints of it:
// x y z qx qy qz qw in SE(3), a robot's joint values in joint space.
std::string layoutOf(const SE3Space&) { return "x y z qx qy qz qw"; }
std::string layoutOf(const JointSpace& j) { return "the " + std::to_string(j.dimension()) + " joint values"; }

State stateOf(const std::vector<double>& v, const SE3Space&, const std::string& file, const std::string& field) {
  if (const std::string problem = stateValuesProblem(v); !problem.empty()) throw InputError(file, field, problem);
  return stateFromValues(v);
}
JointState stateOf(const std::vector<double>& v, const JointSpace& j, const std::string& file, const std::string& field) {
  if (const std::string problem = jointValuesProblem(v, j); !problem.empty()) throw InputError(file, field, problem);
  return jointStateFromValues(v);
}

template <class Space>
std::vector<double> numbersOf(const std::string& text, std::size_t count, const Space& space, const std::string& file,
                              const std::string& field) {
  std::istringstream in(text);
  std::vector<double> v;
  for (std::string word; in >> word;) {
    std::size_t used = 0;
    try {
      v.push_back(std::stod(word, &used));
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != word.size()) throw InputError(file, field, "'" + word + "' is not a number");
  }
  if (v.size() != count)
    throw InputError(file, field, std::to_string(v.size()) + " numbers, expected " + std::to_string(count) +
                                      (count == valueCount(space) ? " (" + layoutOf(space) + ")"
                                                                  : " (a start and a goal: " + layoutOf(space) + " each)"));
  return v;
}

template <class Space>
typename Space::State stateOption(const std::string& text, const char* option, const Space& space) {
  std::string spaced = text;
  std::ranges::replace(spaced, ',', ' ');
  return stateOf(numbersOf(spaced, valueCount(space), space, "command line", option), space, "command line", option);
}

// One query per line, start then goal; blank lines and '#' comments skipped.
template <class Space>
std::vector<BasicQuery<typename Space::State>> readQueries(const std::string& file, const Space& space) {
  std::istringstream in(readFile(file));
  std::vector<BasicQuery<typename Space::State>> out;
  const std::size_t n = valueCount(space);
  std::size_t line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r,") == std::string::npos) continue;
    std::ranges::replace(line, ',', ' ');
    const std::string field = "line " + std::to_string(line_number);
    const auto v = numbersOf(line, 2 * n, space, file, field);
    out.push_back({stateOf({v.begin(), v.begin() + n}, space, file, field + " (start)"),
                   stateOf({v.begin() + n, v.end()}, space, file, field + " (goal)")});
  }
  if (out.empty()) throw InputError(file, "", "no queries (one a line: the start's " + layoutOf(space) + ", then the goal's)");
  return out;
}

// A MotionPlanRequest's ends in the robot's coordinates, by joint name.
std::vector<BasicQuery<JointState>> requestQueries(const std::string& file, const RobotScenario& scenario) {
  const MotionPlanRequestFile r = loadMotionPlanRequest(file);
  if (!scenario.group.empty() && !r.group.empty() && r.group != scenario.group)
    throw InputError(file, "group_name", "is " + r.group + "; the roadmap's group is " + scenario.group);
  const RobotModel& robot = scenario.world->robot();
  return {{jointStateOf(robot, r.start, file, "start_state.joint_state"), goalStateOf(robot, r.goal, file)}};
}
std::vector<Query> requestQueries(const std::string& file, const Scenario&) {
  throw SettingsError("--request: " + file + ": a MotionPlanRequest is a robot's; this roadmap is a rigid body's");
}

template <class Sc>
std::vector<BasicQuery<typename Sc::State>> queriesOf(const Options& o, const Sc& scenario) {
  if (o.query_file) return readQueries(*o.query_file, scenario.space);
  if (o.request) return requestQueries(*o.request, scenario);
  if (!(o.start && o.goal) && !hasOwnQuery(scenario))
    throw SettingsError(scenario.source + " has no start and goal of its own (a robot without a query): give --start "
                        "and --goal, --query-file or --request");
  return {{o.start ? stateOption(*o.start, "--start", scenario.space) : scenario.start,
           o.goal ? stateOption(*o.goal, "--goal", scenario.space) : scenario.goal}};
}

template <class State>
struct Planned {
  std::optional<std::vector<State>> path;
  std::string failure;  // why there is no path
  std::size_t roadmap_vertices = 0;
  double seconds = 0;
  bool by_fallback = false;               // the roadmap had no path; RRTConnect found this one
  std::optional<std::uint64_t> checks{};  // the query's own collision checks (lazy queries, one at a time)
};

// `answer(q)`: the roadmap's path for valid ends, or nothing.
template <class Sc, class Answer>
Planned<typename Sc::State> plan(const Sc& s, Answer&& answer, const BasicQuery<typename Sc::State>& q,
                                 const Options& o, std::size_t index) {
  const Stopwatch clock;
  Planned<typename Sc::State> p;
  p.failure = invalidQuery(s, q);
  if (p.failure.empty()) {
    p.path = answer(q);
    if (!p.path) p.failure = kNoPathReason;
  }
  if (p.path) {
    p.roadmap_vertices = p.path->size() - 2;
  } else if (p.failure == kNoPathReason && o.fallback) {
    const auto r = solveRrtConnect(s, q.start, q.goal, o.fallback_seconds, o.seed + index);
    p.checks = r.collision_checks;
    if (r.solved) p.path = r.raw, p.by_fallback = true;
    else p.failure += "; RRTConnect found none in " + std::to_string(o.fallback_seconds) + " s";
  }
  if (p.path && o.simplify) p.path = simplifyPath(s, *p.path, o.seed + index);
  p.seconds = clock.seconds();
  return p;
}

// Queries answered by a roadmap trusted whole (in parallel) or checked lazily
// in the scene (one at a time, each learning from those before), with the
// seconds of the set-up before the first.
template <class Sc>
struct PlannedSet {
  std::vector<Planned<typename Sc::State>> planned;
  double setup_seconds = 0, seconds = 0;
  unsigned k = 0;
  LazyFigures lazy{};
};

template <class Sc>
PlannedSet<Sc> planSet(const Options& o, const Sc& scenario, const BasicStoredRoadmap<typename Sc::Roadmap>& stored,
                       const QueriesOf<Sc>& queries, const Executor& executor) {
  PlannedSet<Sc> out;
  out.planned.resize(queries.size());
  out.k = queryK(stored, o.roadmap);
  const Stopwatch setup;
  if (o.lazy) {
    BasicLazyQuerier<Sc> lazy(scenario, stored.roadmap, out.k);
    out.setup_seconds = setup.seconds();
    const Stopwatch clock;
    for (std::size_t i = 0; i < queries.size(); ++i) {
      const std::uint64_t before = lazy.counts().collision;
      auto& p = out.planned[i] = plan(scenario, [&](const auto& q) { return lazy.planStates(q); }, queries[i], o, i);
      p.checks = p.checks.value_or(0) + lazy.counts().collision - before;
    }
    out.seconds = clock.seconds(), out.lazy = lazy.figures();
    return out;
  }
  const BasicRoadmapQuerier<Sc> querier(scenario, stored.roadmap, executor, o.certificates, out.k);
  out.setup_seconds = setup.seconds();
  const Stopwatch clock;
  executor.forEach(queries.size(), [&](std::size_t i) {
    out.planned[i] = plan(scenario, [&](const auto& q) { return querier.planStates(q); }, queries[i], o, i);
  });
  out.seconds = clock.seconds();
  return out;
}

template <class State>
std::string matrixOf(const std::vector<State>& path) {
  std::string out;
  char number[32];
  for (const State& s : path) {
    for (const double x : valuesOf(s)) {
      std::snprintf(number, sizeof number, "%.17g ", x);
      out += number;
    }
    out.back() = '\n';
  }
  return out;
}

template <class Metric, class State>
nlohmann::json jsonOf(const Metric& metric, const Planned<State>& p, std::size_t index) {
  nlohmann::json j{{"query", index}, {"answered", p.path.has_value()}, {"seconds", p.seconds}};
  if (p.checks) j["collision_checks"] = *p.checks;
  if (!p.path) return j["failure"] = p.failure, j;
  if (p.by_fallback) j["by"] = "rrtconnect";
  nlohmann::json states = nlohmann::json::array();
  for (const State& s : *p.path) states.push_back(valuesOf(s));
  j["length"] = pathLength(metric, *p.path), j["roadmap_vertices"] = p.roadmap_vertices, j["states"] = states;
  return j;
}

template <class Sc>
int planIn(const Options& o, const Sc& scenario, const BasicStoredRoadmap<typename Sc::Roadmap>& stored) {
  const auto queries = queriesOf(o, scenario);
  const TbbExecutor executor;
  const PlannedSet<Sc> set = planSet(o, scenario, stored, queries, executor);
  const auto& planned = set.planned;

  std::string matrix;
  nlohmann::json report{{"roadmap", o.roadmap}, {"scenario", scenario.name}, {"simplified", o.simplify},
                        {"lazy", o.lazy}, {"k", set.k}, {"queries", nlohmann::json::array()}};
  if (o.lazy) report["lazy_checks"] = toJson(set.lazy);
  std::size_t answered = 0, by_fallback = 0;
  std::uint64_t checks = 0;
  double length = 0;
  for (std::size_t i = 0; i < planned.size(); ++i) {
    const auto& p = planned[i];
    checks += p.checks.value_or(0);
    report["queries"].push_back(jsonOf(stored.roadmap.metric(), p, i));
    if (!p.path) {
      std::fprintf(stderr, "rsec plan: query %zu: %s\n", i, p.failure.c_str());
      continue;
    }
    ++answered, by_fallback += p.by_fallback, length += pathLength(stored.roadmap.metric(), *p.path);
    matrix += (matrix.empty() ? "" : "\n") + matrixOf(*p.path);
  }
  if (o.output) writeFileAtomically(*o.output, matrix);
  if (o.json) writeFileAtomically(*o.json, report.dump(1) + "\n");
  if (!o.output && !o.json && queries.size() == 1 && answered) std::fputs(matrix.c_str(), stdout);
  std::string lazy;
  if (o.lazy)
    lazy = "; checked lazily in " + scenario.name + ": " + std::to_string(set.lazy.vertices_checked) + " vertices (" +
           std::to_string(set.lazy.vertices_refused) + " refused), " + std::to_string(set.lazy.edges_checked) +
           " edges (" + std::to_string(set.lazy.edges_refused) + " refused), " + std::to_string(checks / queries.size()) +
           " collision checks and " + std::to_string(set.seconds / static_cast<double>(queries.size())) + " s a query" +
           (o.fallback ? ", " + std::to_string(by_fallback) + " by RRTConnect" : "");
  std::printf("planned %zu of %zu queries on %s (%zu vertices, k %u%s): mean length %.4g, %.0f queries/s (%.3f s, "
              "after %.3f s of set-up), threads %d%s\n",
              answered, queries.size(), o.roadmap.c_str(), stored.roadmap.vertexCount(), set.k,
              o.simplify ? ", simplified by OMPL's PathSimplifier" : "", answered ? length / answered : 0.0,
              static_cast<double>(queries.size()) / set.seconds, set.seconds, set.setup_seconds,
              o.lazy ? 1 : executor.concurrency(), lazy.c_str());
  return answered == queries.size() ? 0 : 1;
}

int planCommand(const Options& o) {
  std::vector<std::string> outputs;
  for (const auto& f : {o.output, o.json})
    if (f) outputs.push_back(*f);
  std::vector<std::string> inputs{o.roadmap};
  for (const auto& f : {o.query_file, o.request})
    if (f) inputs.push_back(*f);
  checkOutputs(outputs, inputs);
  if (o.fallback && *o.fallback != "rrtconnect") throw SettingsError("--fallback: '" + *o.fallback + "'; the one fallback is rrtconnect");
  if (o.scene && !o.lazy) throw SettingsError("--scene: a changed scene is planned in with --lazy");
  if (!(o.fallback_seconds > 0)) throw SettingsError("--fallback-time: must be positive");
  const auto use = [&](const auto& scenario, const auto& stored) {
    checkOutputs(outputs, scenario.files);
    return planIn(o, scenario, stored);
  };
  // Lazily, any scene of the robot will do; trusted whole, only the roadmap's own.
  if (o.lazy && o.scenario) return withRoadmapInScene(o.roadmap, *o.scenario, o.scene, use);
  if (o.scene) throw SettingsError("--scene: give the robot's .cfg too (-s)");
  return withStoredRoadmap(o.roadmap, o.scenario, use);
}

}  // namespace

void addPlanCommand(CLI::App& app, Run& run) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "plan",
      "Answer queries with a stored roadmap: each end joined to its k nearest vertices whose motion is valid (k as "
      "PRM* for the roadmap's size, as OMPL's PRM does), A* over the roadmap; as in OMPL's PRM, which adds the "
      "start to its roadmap before the goal, the goal also joins the start when the start is among its k nearest "
      "(the path is then the straight motion). Prints the path as OMPL's "
      "PathGeometric::printAsMatrix does (one state a line: x y z qx qy qz qw, or a robot's joint values), or writes it with -o/--json. Exit 1 "
      "when a query has no path (its start or goal invalid, or not connected), naming it");
  cmd->add_option("roadmap", o->roadmap, "The roadmap (.h5)")->required();
  cmd->add_option("--scenario,-s", o->scenario,
                  "The scenario (default: the one the roadmap records); with --lazy, any scene of the same robot");
  cmd->add_flag("--lazy", o->lazy,
                "Plan in a scene the roadmap was not checked in (-s), in the style of LazyPRM: search as if every stored "
                "vertex and edge were valid, check only what the path uses, drop what fails and search again. The "
                "path is the one `rsec plan` gives on the roadmap `rsec revalidate` makes for that scene; queries "
                "run one at a time, each learning from those before. Reports the checks and the time per query");
  cmd->add_option("--scene", o->scene,
                  "With --lazy, a MoveIt PlanningScene (YAML) that stands in for the robot .cfg's own scene");
  cmd->add_option("--fallback", o->fallback,
                  "When the roadmap has no path between valid ends: rrtconnect (OMPL's RRTConnect between the ends, "
                  "its path simplified as the roadmap's would be)");
  cmd->add_option("--fallback-time", o->fallback_seconds, "Seconds RRTConnect may take per query")->capture_default_str();
  cmd->add_option("--start", o->start,
                  "Start state: x,y,z,qx,qy,qz,qw, or a robot's joint values (default: the scenario's start)");
  cmd->add_option("--goal", o->goal, "Goal state, as --start (default: the scenario's goal)");
  cmd->add_option("--query-file", o->query_file,
                  "A file of queries, one a line: the start's numbers (7, or the joint count), then the goal's ('#' "
                  "starts a comment); "
                  "answered in parallel with the roadmap loaded once")
      ->excludes("--start")
      ->excludes("--goal");
  cmd->add_option("--request", o->request,
                  "A MoveIt MotionPlanRequest (YAML): its start_state and joint goal, by joint name, in a robot's "
                  "roadmap (its group must be the roadmap's; a goal tolerance may bring the goal within the limits)")
      ->excludes("--start")
      ->excludes("--goal")
      ->excludes("--query-file");
  cmd->add_flag("--simplify", o->simplify,
                "Simplify each path with OMPL's own PathSimplifier::simplifyMax (shortcuts, vertex reduction, "
                "smoothing), checked by the scenario's collision world");
  cmd->add_option("--seed", o->seed, "Seed of the simplifier (query i uses seed + i)")
      ->check(wholeNumber())
      ->capture_default_str();
  refuseRenamed(*cmd, "--queries", "a file of queries is now --query-file (--queries is a count, in evaluate and batch)");
  cmd->add_option("--output,-o", o->output, "Write the paths here as matrices (a blank line between queries)");
  cmd->add_option("--json", o->json,
                  "Write every query's outcome here: answered, length (rsec's metric), roadmap vertices used, "
                  "seconds, states, or why it failed");
  addCertificatesOption(*cmd, o->certificates);
  cmd->callback([&run, o] { run = [o] { return planCommand(*o); }; });
}

}  // namespace rsec::app
