// rsec plan: answer queries with a stored roadmap, as OMPL's PRM answers
// them (each end joined to its k nearest vertices whose motion is valid, and
// the goal to the start as well when it is among them; A* over the
// roadmap), optionally simplified by OMPL's PathSimplifier.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/commands.h"
#include "common/query_ends.h"
#include "common/roadmap_files.h"
#include "common/state_values.h"
#include "rsec/core/evaluation/evaluation.h"
#include "rsec/core/ompl/path_simplifier.h"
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
  std::optional<std::string> scenario, start, goal, query_file, request, output, json;
  bool simplify = false;
  std::uint64_t seed = 1;
  CertificateMode certificates = CertificateMode::Auto;
  bool quiet = false;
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
  return {{o.start ? stateOption(*o.start, "--start", scenario.space) : scenario.start,
           o.goal ? stateOption(*o.goal, "--goal", scenario.space) : scenario.goal}};
}

template <class State>
struct Planned {
  std::optional<std::vector<State>> path;
  std::string failure;  // why there is no path
  std::size_t roadmap_vertices = 0;
  double seconds = 0;
};

template <class Sc>
Planned<typename Sc::State> plan(const Sc& s, const BasicRoadmapQuerier<Sc>& querier,
                                 const BasicQuery<typename Sc::State>& q, const Options& o, std::size_t index) {
  const Stopwatch clock;
  Planned<typename Sc::State> p;
  p.failure = invalidQuery(s, q);
  if (p.failure.empty()) {
    p.path = querier.planStates(q);
    if (!p.path) p.failure = kNoPathReason;
  }
  if (p.path) {
    p.roadmap_vertices = p.path->size() - 2;
    if (o.simplify) p.path = simplifyPath(s, *p.path, o.seed + index);
  }
  p.seconds = clock.seconds();
  return p;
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
  if (!p.path) return j["failure"] = p.failure, j;
  nlohmann::json states = nlohmann::json::array();
  for (const State& s : *p.path) states.push_back(valuesOf(s));
  j["length"] = pathLength(metric, *p.path), j["roadmap_vertices"] = p.roadmap_vertices, j["states"] = states;
  return j;
}

template <class Sc>
int planIn(const Options& o, const Sc& scenario, const BasicStoredRoadmap<typename Sc::Roadmap>& stored) {
  const auto queries = queriesOf(o, scenario);
  const TbbExecutor executor;
  const Stopwatch setup;
  const BasicRoadmapQuerier<Sc> querier(scenario, stored.roadmap, executor, o.certificates);
  const double setup_seconds = setup.seconds();
  const Stopwatch clock;
  std::vector<Planned<typename Sc::State>> planned(queries.size());
  executor.forEach(queries.size(), [&](std::size_t i) { planned[i] = plan(scenario, querier, queries[i], o, i); });
  const double seconds = clock.seconds();

  std::string matrix;
  nlohmann::json report{{"roadmap", o.roadmap}, {"scenario", scenario.name}, {"simplified", o.simplify},
                        {"queries", nlohmann::json::array()}};
  std::size_t answered = 0;
  double length = 0;
  for (std::size_t i = 0; i < planned.size(); ++i) {
    const auto& p = planned[i];
    report["queries"].push_back(jsonOf(stored.roadmap.metric(), p, i));
    if (!p.path) {
      std::fprintf(stderr, "rsec plan: query %zu: %s\n", i, p.failure.c_str());
      continue;
    }
    ++answered, length += pathLength(stored.roadmap.metric(), *p.path);
    matrix += (matrix.empty() ? "" : "\n") + matrixOf(*p.path);
  }
  if (o.output) writeFileAtomically(*o.output, matrix);
  if (o.json) writeFileAtomically(*o.json, report.dump(1) + "\n");
  if (!o.output && !o.json && queries.size() == 1 && answered) std::fputs(matrix.c_str(), stdout);
  std::printf("planned %zu of %zu queries on %s (%zu vertices%s): mean length %.4g, %.0f queries/s (%.3f s, after "
              "%.3f s of set-up), threads %d\n",
              answered, queries.size(), o.roadmap.c_str(), stored.roadmap.vertexCount(),
              o.simplify ? ", simplified by OMPL's PathSimplifier" : "", answered ? length / answered : 0.0,
              static_cast<double>(queries.size()) / seconds, seconds, setup_seconds, executor.concurrency());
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
  return withStoredRoadmap(o.roadmap, o.scenario, [&](const auto& scenario, const auto& stored) {
    checkOutputs(outputs, scenario.files);
    return planIn(o, scenario, stored);
  });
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
  cmd->add_option("--scenario,-s", o->scenario, "The scenario (default: the one the roadmap records)");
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
