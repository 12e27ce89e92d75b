// The Python module `rsec`: roadmaps as numpy arrays, to and from HDF5, and
// what the command line does (generate, sparsify with any registered method,
// repair, evaluate, plan, revalidate) as functions with keyword settings. Long calls release the
// GIL and report through an optional progress callback; errors are Python
// exceptions carrying the message the command line prints (docs/PYTHON.md).
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <tbb/global_control.h>

#include <limits>
#include <memory>
#include <type_traits>
#include <variant>

#include "common/generation.h"
#include "common/json_records.h"
#include "common/query_ends.h"
#include "common/repair.h"
#include "common/roadmap_files.h"
#include "common/state_values.h"
#include "rsec/sparsify/registry.h"
#include "rsec/core/evaluation/evaluation.h"
#include "rsec/core/ompl/path_simplifier.h"
#include "rsec/core/graph/roadmap_check.h"
#include "rsec/core/revalidation/lazy_querier.h"
#include "rsec/core/revalidation/revalidation.h"
#include "rsec/core/base/stopwatch.h"
#include "rsec/core/base/settings_error.h"
#include "rsec/core/contraction/stretch_repair.h"
#include "rsec/io/errors.h"
#include "rsec/io/scenario_file.h"
#include "rsec/parallel/tbb_executor.h"

namespace py = pybind11;

namespace rsec::python {

namespace {

using app::Generator;

// A roadmap with its provenance, as a file holds it: a rigid body's or a robot's.
struct PyRoadmap {
  std::variant<StoredRoadmap, StoredJointRoadmap> stored;
  const RoadmapInfo& info() const {
    return std::visit([](const auto& s) -> const RoadmapInfo& { return s.info; }, stored);
  }
  const RoadmapGraph& graph() const {
    return std::visit([](const auto& s) -> const RoadmapGraph& { return s.roadmap; }, stored);
  }
};

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Progress = std::optional<std::function<void(const std::string&, std::size_t, std::size_t)>>;

// Calls the Python callback with the GIL held; the C++ side runs without it.
ProgressFn progressOf(const Progress& callback) {
  if (!callback) return {};
  return [callback](const rsec::Progress& p) {
    py::gil_scoped_acquire gil;
    (*callback)(p.stage, p.done, p.total);
  };
}

// A state's numbers: x y z qx qy qz qw, or the joint values in the scenario's order.
using app::valueCount;
std::size_t valueCount(const SE3Metric&) { return 7; }  // a stored rigid body's roadmap knows its metric only
std::string layoutOf(const SE3Space&) { return "7 numbers, x y z qx qy qz qw"; }
std::string layoutOf(const JointSpace& j) { return std::to_string(j.dimension()) + " joint values"; }
using app::valuesOf;

State stateOf(std::span<const double> v, const SE3Space&, const std::string& what) {
  if (const std::string problem = app::stateValuesProblem(v); !problem.empty()) throw SettingsError(what + ": " + problem);
  return app::stateFromValues(v);
}
JointState stateOf(std::span<const double> v, const JointSpace& j, const std::string& what) {
  if (v.size() != valueCount(j)) throw SettingsError(what + ": " + layoutOf(j));
  if (const std::string problem = app::jointValuesProblem(v, j); !problem.empty()) throw SettingsError(what + ": " + problem);
  return app::jointStateFromValues(v);
}

template <class Space>
typename Space::State stateOf(const Array& a, const Space& space, const std::string& what) {
  if (a.ndim() != 1) throw SettingsError(what + ": " + layoutOf(space));
  return stateOf(std::span<const double>(a.data(), static_cast<std::size_t>(a.shape(0))), space, what);
}

template <class State>
py::array_t<double> statesOf(const std::vector<State>& states, std::size_t width) {
  py::array_t<double> out({static_cast<py::ssize_t>(states.size()), static_cast<py::ssize_t>(width)});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < states.size(); ++i) {
    const auto row = valuesOf(states[i]);
    for (std::size_t c = 0; c < width; ++c) a(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(c)) = row[c];
  }
  return out;
}

py::array_t<double> vertexStates(const PyRoadmap& r) {
  return std::visit(
      [](const auto& stored) {
        const auto c = stored.roadmap.compacted();
        std::vector<std::decay_t<decltype(c.state(0))>> states;
        for (VertexId v = 0; v < c.idBound(); ++v) states.push_back(c.state(v));
        return statesOf(states, valueCount(c.metric()));
      },
      r.stored);
}

py::array_t<std::uint32_t> edgesOf(const PyRoadmap& r) {
  const RoadmapGraph& g = r.graph();
  std::vector<VertexId> dense(g.idBound(), kNoVertex);  // compacted ids, as states are numbered
  VertexId next = 0;
  for (VertexId v : g.vertexIds()) dense[v] = next++;
  py::array_t<std::uint32_t> out({static_cast<py::ssize_t>(g.edgeCount()), py::ssize_t{2}});
  auto a = out.mutable_unchecked<2>();
  py::ssize_t i = 0;
  g.forEachEdge([&](VertexId u, VertexId v, double) {
    a(i, 0) = std::min(dense[u], dense[v]), a(i, 1) = std::max(dense[u], dense[v]), ++i;
  });
  return out;
}

// f(scenario, stored): the scenario of the roadmap's kind, found as the command line finds it.
template <class F>
auto withScenario(const PyRoadmap& r, F&& f) {
  return std::visit(
      [&](const auto& stored) {
        if constexpr (std::is_same_v<std::decay_t<decltype(stored)>, StoredJointRoadmap>)
          return f(app::scenarioOfRoadmap<RobotScenario>(stored.info, stored.info.scenario_path), stored);
        else
          return f(app::scenarioOfRoadmap<Scenario>(stored.info, stored.info.scenario_path), stored);
      },
      r.stored);
}

// The other roadmap of a pair, of the first one's kind.
template <class G>
const BasicStoredRoadmap<G>& sameKind(const PyRoadmap& r, const std::string& what) {
  if (const auto* s = std::get_if<BasicStoredRoadmap<G>>(&r.stored)) return *s;
  throw SettingsError(what + ": a roadmap of another state space");
}

// f(scenario) for a built-in name or .cfg path, of either kind.
template <class F>
auto withScenarioNamed(const std::string& name, F&& f) {
  if (isRobotScenario(name)) return f(loadRobotScenario(name));
  return f(loadScenario(name));
}

PyRoadmap load(const std::string& path) {
  const RoadmapHeader header = loadRoadmapHeader(path);
  if (!header.isRobot()) return {loadRoadmap(path)};
  return {loadJointRoadmap(path, app::scenarioOfRoadmap<RobotScenario>(header.info, path).space)};
}

// An original roadmap from arrays: (N, width) states and (M, 2) vertex
// indices, checked in the scenario as `rsec import` checks a file: a state
// out of bounds or in collision, or a motion in collision, is refused, or
// with drop_invalid left out.
PyRoadmap fromArrays(const std::string& scenario_name, const Array& states,
                     const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& edges,
                     bool drop_invalid) {
  return withScenarioNamed(scenario_name, [&](const auto& scenario) {
    const std::size_t width = valueCount(scenario.space);
    if (states.ndim() != 2 || states.shape(1) != static_cast<py::ssize_t>(width))
      throw SettingsError("states: an (N, " + std::to_string(width) + ") array, " + layoutOf(scenario.space));
    if (edges.ndim() != 2 || edges.shape(1) != 2) throw SettingsError("edges: an (M, 2) array of vertex indices");
    typename std::decay_t<decltype(scenario)>::Roadmap g(scenario.space.metric());
    for (py::ssize_t i = 0; i < states.shape(0); ++i)
      g.addVertex(stateOf(std::span<const double>(states.data(i, 0), width), scenario.space,
                          "states[" + std::to_string(i) + "]"));
    const auto e = edges.unchecked<2>();
    for (py::ssize_t i = 0; i < edges.shape(0); ++i) {
      const auto u = e(i, 0), v = e(i, 1);
      if (u < 0 || v < 0 || u >= states.shape(0) || v >= states.shape(0) || u == v)
        throw SettingsError("edges[" + std::to_string(i) + "]: not two distinct vertex indices below " +
                            std::to_string(states.shape(0)));
      g.addEdge(static_cast<VertexId>(u), static_cast<VertexId>(v));
    }
    py::gil_scoped_release released;
    const auto checked = app::screened("from_arrays", g, findDefects(scenario, g, TbbExecutor()), drop_invalid,
                                       "drop_invalid=True");
    return PyRoadmap{BasicStoredRoadmap<decltype(g)>{checked, app::roadmapInfo(scenario_name, scenario, "numpy", "{}", 0)}};
  });
}

// A keyword's whole number, refused as the command line refuses it (a
// SettingsError, not pybind11's TypeError) when negative or too large.
template <typename T>
T whole(const py::int_& value, const std::string& name) {
  const auto wide = value.cast<long long>();
  if (wide < 0 || static_cast<unsigned long long>(wide) > std::numeric_limits<T>::max())
    throw SettingsError(name + ": not a whole number from 0 to " + std::to_string(std::numeric_limits<T>::max()) +
                        ": " + std::to_string(wide));
  return static_cast<T>(wide);
}

// A keyword that is spelt otherwise now, refused naming the new spelling.
void refuseRenamed(const py::object& given, const std::string& old, const std::string& now) {
  if (!given.is_none()) throw SettingsError(old + ": renamed " + now);
}

PyRoadmap generate(const std::string& scenario_name, const py::int_& vertices, const py::int_& seed,
                   const std::optional<py::int_>& k, const std::string& generator_name, const Progress& progress,
                   const py::object& planner, const std::optional<py::int_>& growth_checks,
                   const std::optional<py::int_>& expansion_checks) {
  refuseRenamed(planner, "planner", "generator (rsec or ompl), as `rsec generate --generator`");
  const Generator generator = app::parseGenerator(generator_name);
  app::OmplPhases phases;
  if (growth_checks) phases.growth_checks = whole<std::uint64_t>(*growth_checks, "growth_checks");
  if (expansion_checks) phases.expansion_checks = whole<std::uint64_t>(*expansion_checks, "expansion_checks");
  PrmSettings prm = PrmSettings::preset("normal", whole<std::size_t>(vertices, "vertices"),
                                        k ? std::optional(whole<unsigned>(*k, "k")) : std::nullopt);
  prm.seed = whole<std::uint64_t>(seed, "seed");
  prm.validate();
  return withScenarioNamed(scenario_name, [&](const auto& scenario) {
    py::gil_scoped_release released;
    const TbbExecutor executor;
    auto out = app::generateRoadmap(generator, scenario, prm, executor, progressOf(progress), phases);
    return PyRoadmap{BasicStoredRoadmap<decltype(out.roadmap)>{
        std::move(out.roadmap), app::roadmapInfo(scenario_name, scenario, out.generator, out.parameters.dump(), prm.seed)}};
  });
}

// Settings given as Python keywords: each converted to the text the command line takes.
sparsify::Settings settingsOf(const sparsify::Method& method, const py::kwargs& given) {
  sparsify::Settings s = method.defaults();
  for (const auto& [key, value] : given) {
    std::string text = py::isinstance<py::bool_>(value) ? (value.cast<bool>() ? "true" : "false") : py::str(value).cast<std::string>();
    method.set(s, key.cast<std::string>(), text);
  }
  method.validate(s);
  return s;
}

PyRoadmap sparsify(const PyRoadmap& input, const std::string& method_name, const Progress& progress,
                   const py::kwargs& given) {
  const sparsify::Method& method = sparsify::methodNamed(method_name);
  const sparsify::Settings settings = settingsOf(method, given);
  return withScenario(input, [&](const auto& scenario, const auto& stored) {
    py::gil_scoped_release released;
    const TbbExecutor executor;
    auto out = method.run(settings, stored.roadmap, {scenario, executor, progressOf(progress)});
    const auto info = app::sparsifiedInfo("(python)", stored.info, stored.roadmap.vertexCount(),
                                          stored.roadmap.edgeCount(), scenario, settings, out.facts);
    return PyRoadmap{BasicStoredRoadmap<decltype(out.roadmap)>{std::move(out.roadmap), info}};
  });
}

PyRoadmap repair(const PyRoadmap& original, const PyRoadmap& sparse, double stretch, const py::int_& queries_given,
                 const Progress& progress, const py::object& old_stretch, const py::object& old_queries) {
  refuseRenamed(old_stretch, "stretch", "repair_stretch, as sparsify and `rsec repair` take it");
  refuseRenamed(old_queries, "queries", "repair_queries, as sparsify and `rsec repair` take it");
  const auto queries = whole<std::size_t>(queries_given, "repair_queries");
  StretchRepairSettings{.stretch = stretch}.validate();
  return withScenario(sparse, [&](const auto& scenario, const auto& stored) {
    const auto& base = sameKind<std::decay_t<decltype(stored.roadmap)>>(original, "original");
    py::gil_scoped_release released;
    const TbbExecutor executor;
    return PyRoadmap{app::repairStored(base, "original", stored, "sparse", scenario, executor, stretch, queries,
                                       progressOf(progress))
                         .stored};
  });
}

py::object jsonToPython(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

py::object evaluate(const PyRoadmap& original, const PyRoadmap& sparse, const py::int_& queries_given,
                    const py::int_& connectivity_given, const py::int_& seed_given, bool simplify,
                    const std::string& protocol_name) {
  const QueryProtocol protocol = parseQueryProtocol(protocol_name);
  const auto queries = whole<std::size_t>(queries_given, "queries"),
             connectivity = whole<std::size_t>(connectivity_given, "connectivity");
  const auto seed = whole<std::uint64_t>(seed_given, "seed");
  if (queries == 0) throw SettingsError("queries: at least 1");
  if (connectivity == 0) throw SettingsError("connectivity: at least 1");
  app::requireSameScenario(original.info(), "original", sparse.info(), "sparse");
  const nlohmann::json report = withScenario(original, [&](const auto& scenario, const auto& stored) {
    const auto& other = sameKind<std::decay_t<decltype(stored.roadmap)>>(sparse, "sparse");
    py::gil_scoped_release released;
    const TbbExecutor executor;
    const auto qs = drawQueries(scenario, queries, seed);
    const auto samples = drawConnectivitySamples(scenario, connectivity, seed);
    const auto refine = simplify ? simplifyingRefiner(scenario, seed) : decltype(simplifyingRefiner(scenario, seed))();
    const VertexPairs pairs = drawVertexPairs(stored.roadmap.originalCount(), queries, seed);
    const auto one = [&](const auto& g) {
      return evaluateRoadmap(scenario, g, qs, samples, executor, CertificateMode::Auto, refine, 0, pairs);
    };
    const RoadmapEvaluation base = one(stored.roadmap), e = one(other.roadmap);
    nlohmann::json out = {{"evaluation", app::toJson(e)},
                          {"original", app::toJson(base)},
                          {"protocol", toString(protocol)},
                          {"comparison", app::toJson(compare(base, e, protocol))}};
    if (simplify) out["simplified_comparison"] = app::toJson(compareRefined(base, e));
    return out;
  });
  return jsonToPython(report);
}

// f(scene, stored): the roadmap in another scene of its robot (a built-in
// name or a .cfg path, of the roadmap's kind; a robot's with the same
// joints), its start and goal not required valid, as `rsec revalidate -s`
// loads it.
template <class F>
auto withScene(const PyRoadmap& r, const std::string& scene_name, F&& f) {
  return std::visit(
      [&](const auto& stored) {
        const std::string kind = isRobotScenario(scene_name) ? "a robot's" : "a rigid body's";
        if constexpr (std::is_same_v<std::decay_t<decltype(stored)>, StoredJointRoadmap>) {
          if (!isRobotScenario(scene_name)) throw SettingsError("scenario: " + scene_name + " is " + kind + "; the roadmap is a robot's");
          const RobotScenario scene = loadRobotScenario(scene_name, EndpointCheck::Skip);
          const auto same = [](const JointLimits& a, const JointLimits& b) {
            return a.name == b.name && a.lower == b.lower && a.upper == b.upper && a.continuous == b.continuous;
          };
          if (!std::ranges::equal(stored.roadmap.metric().joints(), scene.space.joints(), same))
            throw SettingsError("scenario: " + scene_name + " moves other joints (or limits) than the roadmap's");
          return f(scene, stored);
        } else {
          if (isRobotScenario(scene_name)) throw SettingsError("scenario: " + scene_name + " is " + kind + "; the roadmap is a rigid body's");
          return f(loadScenario(scene_name, EndpointCheck::Skip), stored);
        }
      },
      r.stored);
}

PyRoadmap revalidateIn(const PyRoadmap& r, const std::string& scene_name, bool repair) {
  return withScene(r, scene_name, [&](const auto& scene, const auto& stored) {
    py::gil_scoped_release released;
    const TbbExecutor executor;
    const Stopwatch clock;
    auto out = revalidate(scene, stored.roadmap, executor,
                          {.repair = repair, .certificates = calibrateCertificates(scene, CertificateMode::Auto)});
    const RoadmapInfo info =
        app::revalidatedInfo("(python)", stored, scene_name, scene, repair, clock.seconds(), app::toJson(out.figures));
    return PyRoadmap{BasicStoredRoadmap<decltype(out.roadmap)>{std::move(out.roadmap), info}};
  });
}

// The roadmap's path for a valid query: trusted whole in its own scene, or
// checked lazily in another (`rsec plan --lazy -s`); its k as the command line's.
template <class Sc, class G>
auto roadmapPath(const Sc& scenario, const BasicStoredRoadmap<G>& stored, const BasicQuery<typename Sc::State>& q,
                 bool lazy) {
  const unsigned k = app::queryK(stored, "roadmap");
  if (lazy) return BasicLazyQuerier<Sc>(scenario, stored.roadmap, k).planStates(q);
  const TbbExecutor executor;
  return BasicRoadmapQuerier<Sc>(scenario, stored.roadmap, executor, CertificateMode::Auto, k).planStates(q);
}

// No path is not an error, so it is None; why is said as `rsec plan --json` says it, as a warning.
py::object plan(const PyRoadmap& r, const std::optional<Array>& start, const std::optional<Array>& goal,
                bool simplify, const py::int_& seed_given, const std::optional<std::string>& scene, bool lazy) {
  const auto seed = whole<std::uint64_t>(seed_given, "seed");
  if (scene && !lazy) throw SettingsError("scenario: another scene is planned in with lazy=True");
  const auto planIn = [&](const auto& scenario, const auto& stored) -> py::object {
    if (!(start && goal) && !app::hasOwnQuery(scenario))
      throw SettingsError(scenario.source + " has no start and goal of its own (a robot without a query): give start and goal");
    const BasicQuery<std::decay_t<decltype(scenario.start)>> q{
        start ? stateOf(*start, scenario.space, "start") : scenario.start,
        goal ? stateOf(*goal, scenario.space, "goal") : scenario.goal};
    const auto noPath = [](const std::string& why) {
      if (PyErr_WarnEx(PyExc_RuntimeWarning, ("rsec.plan: " + why).c_str(), 2) != 0) throw py::error_already_set();
      return py::none();
    };
    if (const std::string why = app::invalidQuery(scenario, q); !why.empty()) return noPath(why);
    std::optional<std::vector<std::decay_t<decltype(scenario.start)>>> path;
    {
      py::gil_scoped_release released;
      path = roadmapPath(scenario, stored, q, lazy);
      if (path && simplify) path = simplifyPath(scenario, *path, seed);
    }
    if (!path) return noPath(app::kNoPathReason);
    return statesOf(*path, valueCount(scenario.space));
  };
  return scene ? withScene(r, *scene, planIn) : withScenario(r, planIn);
}

// --threads: TBB's limit, held for the rest of the process or until set again.
void setThreads(const py::int_& threads) {
  static std::unique_ptr<tbb::global_control> limit;
  const auto n = whole<std::size_t>(threads, "threads");
  if (n == 0) throw SettingsError("threads: at least 1");
  limit.reset();
  limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, n);
}

}  // namespace

PYBIND11_MODULE(rsec, m) {
  m.doc() = "rsec: roadmap sparsification by edge contraction (RSEC), PRM* generation, evaluation and planning";
  // The command line's exit code 2 (bad input); both carry its message.
  py::register_exception<SettingsError>(m, "SettingsError", PyExc_ValueError);
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<OutputError>(m, "OutputError", PyExc_OSError);

  py::class_<PyRoadmap>(m, "Roadmap", "A roadmap with its provenance, as an rsec HDF5 file holds it")
      .def_property_readonly("states", &vertexStates,
                             "(N, 7) float64: x y z qx qy qz qw per vertex; a robot's (N, n): its joint values")
      .def_property_readonly("edges", &edgesOf, "(M, 2) uint32: row numbers of states, u < v")
      .def_property_readonly("vertex_count", [](const PyRoadmap& r) { return r.graph().vertexCount(); })
      .def_property_readonly("edge_count", [](const PyRoadmap& r) { return r.graph().edgeCount(); })
      .def_property_readonly("generator", [](const PyRoadmap& r) { return r.info().generator; })
      .def_property_readonly("scenario", [](const PyRoadmap& r) { return r.info().scenario; })
      .def_property_readonly("parameters",
                             [](const PyRoadmap& r) { return jsonToPython(nlohmann::json::parse(r.info().parameters)); })
      .def("save",
           [](const PyRoadmap& r, const std::string& path) {
             std::visit([&](const auto& s) { saveRoadmap(path, s.roadmap, s.info); }, r.stored);
           },
           py::arg("path"), "Write it as rsec's HDF5 format (docs/FORMAT.md), atomically")
      .def("__repr__", [](const PyRoadmap& r) {
        return "<rsec.Roadmap " + r.info().generator + " on " + r.info().scenario + ": " +
               std::to_string(r.graph().vertexCount()) + " vertices, " + std::to_string(r.graph().edgeCount()) +
               " edges>";
      });

  m.def("load", &load, py::arg("path"),
        "Read an rsec HDF5 roadmap (every dataset checked; a robot's in the joints of the scenario it names)");
  m.def("from_arrays", &fromArrays, py::arg("scenario"), py::arg("states"), py::arg("edges"),
        py::arg("drop_invalid") = false,
        "An original roadmap of the scenario from (N, 7) states (a robot's: (N, n) joint values) and (M, 2) edges, "
        "checked as `rsec import` checks a file: a state out of bounds or in collision, or an edge whose motion "
        "collides, raises InputError, or with drop_invalid=True is left out");
  m.def("generate", &generate, py::arg("scenario"), py::arg("vertices") = 5000, py::arg("seed") = 1,
        py::arg("k") = py::none(), py::arg("generator") = "rsec", py::arg("progress") = py::none(),
        py::arg("planner") = py::none(), py::arg("growth_checks") = py::none(), py::arg("expansion_checks") = py::none(),
        "A PRM* roadmap of a scenario (a built-in name or a .cfg path): generator 'rsec' (parallel, k-nearest) or "
        "'ompl' (OMPL's own PRMstar, its phases budgeted by growth_checks and expansion_checks as "
        "`rsec generate --growth-checks/--expansion-checks`); progress(stage, done, total) is called as it runs");
  m.def("sparsify", &sparsify, py::arg("roadmap"), py::arg("method") = "rsec", py::arg("progress") = py::none(),
        "Sparsify with a registered method (rsec, spanner, hybrid, relaxed, greedy_spanner, spars2); its settings "
        "as keywords, named as `rsec sparsify` takes them (drift=0.04, heuristic='deg_sum', k=3, ...)");
  m.def("repair", &repair, py::arg("original"), py::arg("sparse"), py::arg("repair_stretch") = 1.5,
        py::arg("repair_queries") = 0, py::arg("progress") = py::none(), py::arg("stretch") = py::none(),
        py::arg("queries") = py::none(),
        "The global stretch repair alone on rsec's (or relaxed's) contraction of `original`, as `rsec repair`: the "
        "roadmap sparsify(original, repair_stretch=..., repair_queries=..., ...) gives, in seconds");
  m.def("evaluate", &evaluate, py::arg("original"), py::arg("sparse"), py::arg("queries") = 150,
        py::arg("connectivity") = 1000, py::arg("seed") = 1, py::arg("simplify") = false,
        py::arg("protocol") = "joined",
        "Compare a sparse roadmap with its original as `rsec evaluate --json` does; a dict. Both must be of the "
        "same scenario. protocol: how a query's length is counted, joined, graph or vertices (rsec evaluate "
        "--protocol)");
  m.def("plan", &plan, py::arg("roadmap"), py::arg("start") = py::none(), py::arg("goal") = py::none(),
        py::arg("simplify") = false, py::arg("seed") = 1, py::arg("scenario") = py::none(), py::arg("lazy") = false,
        "A path from start to goal (default: the scenario's) as a (K, 7) array (a robot's: (K, n)), or None when "
        "there is none, with a RuntimeWarning saying why (an end out of bounds or in collision, naming what "
        "collides, or no connection). lazy=True checks only what the path uses, as `rsec plan --lazy`, in "
        "`scenario` (another scene of the roadmap's robot; default: its own)");
  m.def("revalidate", &revalidateIn, py::arg("roadmap"), py::arg("scenario"), py::arg("repair") = false,
        "The roadmap as another scene of its robot (a built-in name or a .cfg path) allows it, as `rsec "
        "revalidate`: vertices and edges in collision go, what was lost is in .parameters['revalidation']; "
        "repair=True brings back the originals the scene allows");
  m.def("set_threads", &setThreads, py::arg("threads"),
        "How many worker threads the parallel stages use from now on (default: all cores), as --threads");
}

}  // namespace rsec::python
