// rsec bench DIR --robot ROBOT.cfg: a problem set as MotionBenchMaker lays
// it out (sceneNNNN.yaml and requestNNNN.yaml, in one folder or a folder per
// class), every problem loaded into the robot's cell and solved by OMPL's
// RRTConnect in process, and with --roadmap by each roadmap planned in
// lazily there (RRTConnect for the time left when it has no path), one at a
// time so that times compare; a JSON per problem and a table per class and route.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <atomic>
#include <mutex>
#include <string_view>
#include <thread>

#include "common/commands.h"
#include "common/console.h"
#include "common/json_records.h"
#include "common/roadmap_files.h"
#include "rsec/core/base/settings_error.h"
#include "rsec/core/base/stopwatch.h"
#include "rsec/core/ompl/path_simplifier.h"
#include "rsec/core/ompl/rrt_connect.h"
#include "rsec/core/revalidation/lazy_querier.h"
#include "rsec/io/roadmap_h5.h"
#include "rsec/io/atomic_file.h"
#include "rsec/io/errors.h"
#include "rsec/io/moveit_yaml.h"
#include "rsec/io/scenario_file.h"

namespace rsec::app {

namespace {

namespace fs = std::filesystem;

struct Options {
  std::string dir, robot, out = "bench";
  std::vector<std::string> roadmaps;  // each a route of its own, beside RRTConnect
  std::optional<double> time_limit;
  std::uint64_t seed = 1;
  unsigned jobs = 1;
  bool quiet = false;
};

struct Problem {
  std::string set, id, scene, request;  // set: the class's folder name
};

// N of a file named sceneN.yaml, N digits; empty for any other name.
std::string sceneNumber(std::string_view name) {
  constexpr std::string_view kPrefix = "scene", kSuffix = ".yaml";
  if (!name.starts_with(kPrefix) || !name.ends_with(kSuffix)) return {};
  name = name.substr(kPrefix.size(), name.size() - kPrefix.size() - kSuffix.size());
  return std::ranges::all_of(name, [](unsigned char c) { return std::isdigit(c); }) ? std::string(name) : "";
}

// The problems of one folder, by number: sceneN.yaml with requestN.yaml.
std::vector<Problem> problemsIn(const fs::path& dir) {
  std::vector<Problem> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = sceneNumber(e.path().filename().string());
    if (!e.is_regular_file() || n.empty()) continue;
    const fs::path request = dir / ("request" + n + ".yaml");
    if (!fs::exists(request)) throw InputError(e.path().string(), "", "no " + request.filename().string() + " beside it");
    out.push_back({dir.filename().string(), n, e.path().string(), request.string()});
  }
  return out;
}

// DIR's own problems, else those of each folder in it (a class each).
std::vector<Problem> findProblems(const std::string& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir, "", "not a folder");
  std::vector<Problem> all = problemsIn(dir);
  if (all.empty())
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_directory())
        for (auto& p : problemsIn(e.path())) all.push_back(std::move(p));
  if (all.empty()) throw InputError(dir, "", "no sceneNNNN.yaml with requestNNNN.yaml in it or in a folder of it");
  std::sort(all.begin(), all.end(), [](const Problem& a, const Problem& b) {
    return std::tie(a.set, a.id) < std::tie(b.set, b.id);
  });
  return all;
}

// One problem by one route: RRTConnect, or a roadmap planned in lazily.
struct Outcome {
  bool loaded = false, start_valid = false, goal_valid = false, solved = false;
  bool by_fallback = false;  // the roadmap had no path; RRTConnect found this one
  std::string why;           // what kept it from being solved
  double time_limit = 0, seconds = 0, raw_length = 0, simplified_length = 0;
  double simplify_seconds = 0;  // of `seconds`, OMPL's PathSimplifier's
  std::uint64_t collision_checks = 0;
  std::optional<LazyFigures> lazy{};  // what the roadmap's lazy checks found
};

// The routes: RRTConnect first, then each roadmap (loaded once, in the robot's joints).
struct Route {
  std::string name, path;
  std::optional<StoredJointRoadmap> roadmap;
};

double lengthOf(const JointSpace& space, const std::vector<JointState>& path) {
  double l = 0;
  for (std::size_t i = 1; i < path.size(); ++i) l += space.distance(path[i - 1], path[i]);
  return l;
}

// RRTConnect for the whole time, or the roadmap checked lazily in the
// problem's scene (in the style of LazyPRM) with RRTConnect for the time left when it has no
// path; either path then simplified by OMPL's PathSimplifier.
Outcome solveBy(const Route& route, const RobotScenario& s, Outcome out, std::uint64_t seed) {
  const Stopwatch clock;
  std::vector<JointState> raw;
  std::atomic<std::uint64_t> checks{0};
  if (route.roadmap) {
    LazyJointQuerier lazy(s, route.roadmap->roadmap, queryK(*route.roadmap, route.path));
    if (auto path = lazy.planStates({s.start, s.goal})) raw = std::move(*path);
    checks += lazy.counts().collision;
    out.lazy = lazy.figures();
  }
  std::vector<JointState> simplified;
  if (raw.empty()) {
    const double left = out.time_limit - clock.seconds();
    const auto r = solveRrtConnect(s, s.start, s.goal, std::max(left, 0.0), seed);
    checks += r.collision_checks;
    if (r.solved) raw = r.raw, simplified = r.simplified, out.by_fallback = route.roadmap.has_value();
    out.simplify_seconds = r.simplify_seconds;
  } else {
    const Stopwatch simplifying;
    simplified = simplifyPath(s, raw, seed, &checks);
    out.simplify_seconds = simplifying.seconds();
  }
  out.solved = !raw.empty(), out.seconds = clock.seconds(), out.collision_checks = checks;
  if (!out.solved) out.why = "no path within " + std::to_string(out.time_limit) + " s";
  out.raw_length = lengthOf(s.space, raw), out.simplified_length = lengthOf(s.space, simplified);
  return out;
}

// The problem by every route, its scene loaded once.
std::vector<Outcome> solve(const Options& o, const Problem& p, const std::vector<Route>& routes) {
  Outcome out;
  std::optional<RobotScenario> s;
  try {
    s.emplace(loadRobotScenario(o.robot, EndpointCheck::Skip, nullptr, {p.scene, p.request}));
    out.time_limit = o.time_limit ? *o.time_limit : loadMotionPlanRequest(p.request).allowed_planning_time.value_or(5.0);
  } catch (const InputError& e) {
    out.why = e.what();
    return std::vector<Outcome>(routes.size(), out);
  }
  out.loaded = true;
  const std::string start = s->world->whyInvalid(s->start), goal = s->world->whyInvalid(s->goal);
  out.start_valid = start.empty(), out.goal_valid = goal.empty();
  if (!out.start_valid || !out.goal_valid) {
    out.why = !start.empty() ? "start is invalid: " + start : "goal is invalid: " + goal;
    return std::vector<Outcome>(routes.size(), out);
  }
  std::vector<Outcome> by;
  for (const Route& r : routes) by.push_back(solveBy(r, *s, out, o.seed));
  return by;
}

nlohmann::json toJson(const Problem& p, const Outcome& r) {
  nlohmann::json j{{"set", p.set},           {"problem", p.id},           {"scene", p.scene}, {"by_fallback", r.by_fallback},
                   {"request", p.request},   {"scene_loaded", r.loaded},  {"start_valid", r.start_valid},
                   {"goal_valid", r.goal_valid}, {"solved", r.solved},    {"time_limit", r.time_limit},
                   {"seconds", r.seconds},   {"collision_checks", r.collision_checks}};
  if (r.solved) j["raw_length"] = r.raw_length, j["simplified_length"] = r.simplified_length;
  if (r.simplify_seconds > 0) j["simplify_seconds"] = r.simplify_seconds;
  if (r.lazy) j["lazy_checks"] = app::toJson(*r.lazy);
  if (!r.why.empty()) j["why"] = r.why;
  return j;
}

// The value at quantile q of v (nearest rank; 0 for none).
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - (q > 0))];
}

// A row per class and route: how many loaded, valid, solved (and of those by
// the fallback); median and 95th-percentile time, the median before
// simplifying, mean lengths and checks of the solved.
std::string table(const std::vector<Problem>& problems, const std::vector<std::vector<Outcome>>& outcomes,
                  const std::vector<Route>& routes) {
  std::map<std::string, std::vector<std::size_t>> by;
  for (std::size_t i = 0; i < problems.size(); ++i) by[problems[i].set].push_back(i);
  std::string s =
      "| set | route | problems | loaded | start valid | goal valid | solved | by fallback | median s | p95 s | median s "
      "before simplifying | mean simplified length | mean checks |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [set, rows] : by) {
    for (std::size_t k = 0; k < routes.size(); ++k) {
      std::size_t loaded = 0, start = 0, goal = 0, solved = 0, fallback = 0;
      double length = 0, checks = 0;
      std::vector<double> seconds, planning;
      for (std::size_t i : rows) {
        const Outcome& r = outcomes[i][k];
        loaded += r.loaded, start += r.start_valid, goal += r.goal_valid;
        if (!r.solved) continue;
        ++solved, fallback += r.by_fallback, length += r.simplified_length;
        seconds.push_back(r.seconds), planning.push_back(r.seconds - r.simplify_seconds);
        checks += static_cast<double>(r.collision_checks);
      }
      char line[512];
      std::snprintf(line, sizeof line, "| %s | %s | %zu | %zu | %zu | %zu | %zu | %zu | %.4f | %.4f | %.4f | %.3f | %.0f |\n",
                    set.c_str(), routes[k].name.c_str(), rows.size(), loaded, start, goal, solved, fallback,
                    quantile(seconds, 0.5), quantile(seconds, 0.95), quantile(planning, 0.5),
                    solved ? length / solved : 0.0, solved ? checks / solved : 0.0);
      s += line;
    }
  }
  return s;
}

// RRTConnect, then each roadmap, loaded in the joints of the first problem's cell.
std::vector<Route> routesOf(const Options& o, const Problem& first) {
  std::vector<Route> routes{{"rrtconnect", "", std::nullopt}};
  if (o.roadmaps.empty()) return routes;
  const RobotScenario s = loadRobotScenario(o.robot, EndpointCheck::Skip, nullptr, {first.scene, first.request});
  for (const auto& path : o.roadmaps)
    routes.push_back({"lazy " + fs::path(path).filename().string(), path, loadJointRoadmap(path, s.space)});
  return routes;
}

int bench(const Options& o) {
  if (o.time_limit && !(*o.time_limit > 0)) throw SettingsError("--time-limit: must be positive");
  const std::vector<Problem> problems = findProblems(o.dir);
  if (!isRobotScenario(o.robot)) throw InputError(o.robot, "urdf", "a robot's .cfg is needed (--robot)");
  const std::vector<Route> routes = routesOf(o, problems.front());
  fs::create_directories(fs::path(o.out) / "problems");
  const Stopwatch clock;
  ProgressPrinter progress(o.quiet);
  std::vector<std::vector<Outcome>> outcomes(problems.size());
  // --jobs workers take the next problem in turn; each problem's world is its own.
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex report;
  const auto work = [&] {
    for (std::size_t i; (i = next++) < problems.size();) {
      const Problem& p = problems[i];
      outcomes[i] = solve(o, p, routes);
      nlohmann::json j = toJson(p, outcomes[i][0]);
      for (std::size_t k = 1; k < routes.size(); ++k) j["routes"][routes[k].name] = toJson(p, outcomes[i][k]);
      writeFileAtomically((fs::path(o.out) / "problems" / (p.set + "-" + p.id + ".json")).string(), j.dump(1) + "\n");
      const std::lock_guard lock(report);
      progress(Progress{"bench", ++done, problems.size(), p.set + "/" + p.id, "problems"});
    }
  };
  std::vector<std::thread> workers;
  for (unsigned w = 1; w < std::min<std::size_t>(o.jobs, problems.size()); ++w) workers.emplace_back(work);
  work();
  for (auto& t : workers) t.join();
  progress.finish();
  const std::string text = table(problems, outcomes, routes);
  std::string args;
  for (const auto& r : o.roadmaps) args += " --roadmap " + r;
  writeFileAtomically((fs::path(o.out) / "bench.md").string(),
                      "# rsec bench " + o.dir + " --robot " + o.robot + args +
                          "\n\nOMPL's RRTConnect, or a roadmap checked lazily in each problem's scene with "
                          "RRTConnect for the time left when it has no path; then OMPL's PathSimplifier. One "
                          "problem at a time" + (o.jobs > 1 ? " per job (" + std::to_string(o.jobs) + " jobs)" : "") +
                          ".\n\n" + text);
  std::fputs(text.c_str(), stdout);
  const auto count = [&](bool Outcome::*f) {
    return std::count_if(outcomes.begin(), outcomes.end(), [f](const std::vector<Outcome>& r) { return r[0].*f; });
  };
  std::printf("benched %zu problems of %s in %.1f s: %td loaded, %td with valid ends, %td solved -> %s\n",
              problems.size(), o.dir.c_str(), clock.seconds(), count(&Outcome::loaded), count(&Outcome::goal_valid),
              count(&Outcome::solved), o.out.c_str());
  return count(&Outcome::loaded) == static_cast<std::ptrdiff_t>(problems.size()) ? 0 : 1;
}

}  // namespace

void addBenchCommand(CLI::App& app, Run& run) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "bench",
      "Solve a problem set as MotionBenchMaker lays it out (sceneNNNN.yaml and requestNNNN.yaml, in DIR or in a "
      "folder per class) with OMPL's RRTConnect in the robot's cell (and with each --roadmap, checked lazily in "
      "the cell), then OMPL's PathSimplifier, one problem at a time (--jobs: several). Writes OUT/problems/SET-N.json (scene loaded, start and goal valid, solved, time, raw and simplified "
      "length, collision checks; per route with --roadmap) and OUT/bench.md (a row per class and route). Exit 1 when a problem could not be read");
  cmd->add_option("dir", o->dir, "The problem set's folder")->required();
  cmd->add_option("--robot", o->robot, "The robot's .cfg (urdf, srdf, group); each problem's scene and request "
                                       "stand in for its own")
      ->required();
  cmd->add_option("--roadmap", o->roadmaps,
                  "A roadmap of the robot (for it alone or any scene: rsec generate on a .cfg without a scene) to "
                  "plan each problem with as well, checked lazily in the problem's scene (rsec plan --lazy) with "
                  "RRTConnect for the time left when it has no path; a route of its own in the table (repeat for "
                  "several)");
  cmd->add_option("--out,-o", o->out, "Output folder")->capture_default_str();
  cmd->add_option("--time-limit", o->time_limit,
                  "Seconds per problem (default: the request's allowed_planning_time, else 5)");
  cmd->add_option("--seed", o->seed, "OMPL's seed for every problem")->capture_default_str();
  cmd->add_option("--jobs,-j", o->jobs,
                  "Problems solved at once, for throughput (their times then share the cores: compare times at 1)")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
  cmd->add_flag("--quiet,-q", o->quiet, "No progress output");
  cmd->callback([&run, o] { run = [o] { return bench(*o); }; });
}

}  // namespace rsec::app
