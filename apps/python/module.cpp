// The Python module `rsec`: roadmaps as numpy arrays, to and from HDF5, and
// what the command line does (generate, sparsify with any registered method,
// repair, evaluate, plan) as functions with keyword settings. Long calls release the
// GIL and report through an optional progress callback; errors are Python
// exceptions carrying the message the command line prints (docs/PYTHON.md).
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "common/generation.h"
#include "common/json_records.h"
#include "common/repair.h"
#include "common/roadmap_files.h"
#include "common/state_values.h"
#include "methods/method.h"
#include "rsec/core/evaluation.h"
#include "rsec/core/path_simplifier.h"
#include "rsec/core/settings_error.h"
#include "rsec/io/errors.h"
#include "rsec/io/scenario_file.h"
#include "rsec/parallel/tbb_executor.h"

namespace py = pybind11;

namespace rsec::python {

namespace {

using app::Generator;

// A roadmap with its provenance, as a file holds it.
struct PyRoadmap {
  StoredRoadmap stored;
  const Roadmap& g() const { return stored.roadmap; }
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

py::array_t<double> statesOf(const std::vector<State>& states) {
  py::array_t<double> out({static_cast<py::ssize_t>(states.size()), py::ssize_t{7}});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < states.size(); ++i) {
    const auto row = app::valuesOf(states[i]);
    for (int c = 0; c < 7; ++c) a(static_cast<py::ssize_t>(i), c) = row[c];
  }
  return out;
}

State stateOf(std::span<const double> v, const std::string& what) {
  if (const std::string problem = app::stateValuesProblem(v); !problem.empty()) throw SettingsError(what + ": " + problem);
  return app::stateFromValues(v);
}

State stateOf(const Array& a, const std::string& what) {
  if (a.ndim() != 1) throw SettingsError(what + ": 7 numbers, x y z qx qy qz qw");
  return stateOf(std::span<const double>(a.data(), static_cast<std::size_t>(a.shape(0))), what);
}

py::array_t<double> vertexStates(const PyRoadmap& r) {
  const Roadmap c = r.g().compacted();
  std::vector<State> states;
  for (VertexId v = 0; v < c.idBound(); ++v) states.push_back(c.state(v));
  return statesOf(states);
}

py::array_t<std::uint32_t> edgesOf(const PyRoadmap& r) {
  const Roadmap c = r.g().compacted();
  py::array_t<std::uint32_t> out({static_cast<py::ssize_t>(c.edgeCount()), py::ssize_t{2}});
  auto a = out.mutable_unchecked<2>();
  py::ssize_t i = 0;
  c.forEachEdge([&](VertexId u, VertexId v, double) { a(i, 0) = std::min(u, v), a(i, 1) = std::max(u, v), ++i; });
  return out;
}

// An original roadmap from arrays: (N, 7) states and (M, 2) vertex indices.
PyRoadmap fromArrays(const std::string& scenario_name, const Array& states,
                     const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& edges) {
  if (states.ndim() != 2 || states.shape(1) != 7) throw SettingsError("states: an (N, 7) array, x y z qx qy qz qw");
  if (edges.ndim() != 2 || edges.shape(1) != 2) throw SettingsError("edges: an (M, 2) array of vertex indices");
  const Scenario scenario = loadScenario(scenario_name);
  PyRoadmap r;
  for (py::ssize_t i = 0; i < states.shape(0); ++i)
    r.stored.roadmap.addVertex(stateOf(std::span<const double>(states.data(i, 0), 7), "states[" + std::to_string(i) + "]"));
  const auto e = edges.unchecked<2>();
  for (py::ssize_t i = 0; i < edges.shape(0); ++i) {
    const auto u = e(i, 0), v = e(i, 1);
    if (u < 0 || v < 0 || u >= states.shape(0) || v >= states.shape(0) || u == v)
      throw SettingsError("edges[" + std::to_string(i) + "]: not two distinct vertex indices below " +
                          std::to_string(states.shape(0)));
    r.stored.roadmap.addEdge(static_cast<VertexId>(u), static_cast<VertexId>(v));
  }
  r.stored.info = app::roadmapInfo(scenario_name, scenario, "numpy", "{}", 0);
  return r;
}

PyRoadmap generate(const std::string& scenario_name, std::size_t vertices, std::uint64_t seed,
                   std::optional<unsigned> k, const std::string& planner, const Progress& progress) {
  const Generator generator = app::parseGenerator(planner);
  PrmSettings prm = PrmSettings::preset("normal", vertices, k);
  prm.seed = seed;
  const Scenario scenario = loadScenario(scenario_name);
  py::gil_scoped_release released;
  const TbbExecutor executor;
  app::Generated out = app::generateRoadmap(generator, scenario, prm, executor, progressOf(progress));
  return {{std::move(out.roadmap),
           app::roadmapInfo(scenario_name, scenario, out.generator, out.parameters.dump(), seed)}};
}

// Settings given as Python keywords: each converted to the text the command line takes.
app::Settings settingsOf(const app::Method& method, const py::kwargs& given) {
  app::Settings s = method.defaults();
  for (const auto& [key, value] : given) {
    std::string text = py::isinstance<py::bool_>(value) ? (value.cast<bool>() ? "true" : "false") : py::str(value).cast<std::string>();
    method.set(s, key.cast<std::string>(), text);
  }
  method.validate(s);
  return s;
}

PyRoadmap sparsify(const PyRoadmap& input, const std::string& method_name, const Progress& progress,
                   const py::kwargs& given) {
  const app::Method& method = app::methodNamed(method_name);
  const app::Settings settings = settingsOf(method, given);
  const Scenario scenario = app::scenarioOfRoadmap(input.stored, input.stored.info.scenario_path);
  py::gil_scoped_release released;
  const TbbExecutor executor;
  const app::Sparsified out = method.run(settings, input.g(), {scenario, executor, progressOf(progress)});
  return {{out.roadmap, app::sparsifiedInfo("(python)", input.stored.info, input.g().vertexCount(),
                                            input.g().edgeCount(), scenario, settings, out.facts)}};
}

PyRoadmap repair(const PyRoadmap& original, const PyRoadmap& sparse, double stretch, std::size_t queries,
                 const Progress& progress) {
  const Scenario scenario = app::scenarioOfRoadmap(sparse.stored, sparse.stored.info.scenario_path);
  py::gil_scoped_release released;
  const TbbExecutor executor;
  return {app::repairStored(original.stored, "original", sparse.stored, "sparse", scenario, executor, stretch, queries,
                            progressOf(progress))
              .stored};
}

py::object jsonToPython(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

py::object evaluate(const PyRoadmap& original, const PyRoadmap& sparse, std::size_t queries, std::size_t connectivity,
                    std::uint64_t seed, bool simplify) {
  const Scenario scenario = app::scenarioOfRoadmap(original.stored, original.stored.info.scenario_path);
  nlohmann::json report;
  {
    py::gil_scoped_release released;
    const TbbExecutor executor;
    const auto qs = drawQueries(scenario, queries, seed);
    const auto samples = drawConnectivitySamples(scenario, connectivity, seed);
    const PathRefiner refine = simplify ? simplifyingRefiner(scenario, seed) : PathRefiner();
    const auto one = [&](const Roadmap& g) {
      return evaluateRoadmap(scenario, g, qs, samples, executor, CertificateMode::Auto, refine);
    };
    const RoadmapEvaluation base = one(original.g()), e = one(sparse.g());
    report = {{"evaluation", app::toJson(e)}, {"original", app::toJson(base)}, {"comparison", app::toJson(compare(base, e))}};
    if (simplify) report["simplified_comparison"] = app::toJson(compareRefined(base, e));
  }
  return jsonToPython(report);
}

py::object plan(const PyRoadmap& r, const std::optional<Array>& start, const std::optional<Array>& goal,
                bool simplify, std::uint64_t seed) {
  const Scenario scenario = app::scenarioOfRoadmap(r.stored, r.stored.info.scenario_path);
  const Query q{start ? stateOf(*start, "start") : scenario.start, goal ? stateOf(*goal, "goal") : scenario.goal};
  std::optional<std::vector<State>> path;
  {
    py::gil_scoped_release released;
    const TbbExecutor executor;
    const RoadmapQuerier querier(scenario, r.g(), executor);
    path = querier.planStates(q);
    if (path && simplify) path = simplifyPath(scenario, *path, seed);
  }
  if (!path) return py::none();
  return statesOf(*path);
}

}  // namespace

PYBIND11_MODULE(rsec, m) {
  m.doc() = "rsec: roadmap sparsification by edge contraction (RSEC), PRM* generation, evaluation and planning";
  // The command line's exit code 2 (bad input); both carry its message.
  py::register_exception<SettingsError>(m, "SettingsError", PyExc_ValueError);
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<OutputError>(m, "OutputError", PyExc_OSError);

  py::class_<PyRoadmap>(m, "Roadmap", "A roadmap with its provenance, as an rsec HDF5 file holds it")
      .def_property_readonly("states", &vertexStates, "(N, 7) float64: x y z qx qy qz qw per vertex")
      .def_property_readonly("edges", &edgesOf, "(M, 2) uint32: row numbers of states, u < v")
      .def_property_readonly("vertex_count", [](const PyRoadmap& r) { return r.g().vertexCount(); })
      .def_property_readonly("edge_count", [](const PyRoadmap& r) { return r.g().edgeCount(); })
      .def_property_readonly("generator", [](const PyRoadmap& r) { return r.stored.info.generator; })
      .def_property_readonly("scenario", [](const PyRoadmap& r) { return r.stored.info.scenario; })
      .def_property_readonly("parameters",
                             [](const PyRoadmap& r) { return jsonToPython(nlohmann::json::parse(r.stored.info.parameters)); })
      .def("save", [](const PyRoadmap& r, const std::string& path) { saveRoadmap(path, r.g(), r.stored.info); },
           py::arg("path"), "Write it as rsec's HDF5 format (docs/FORMAT.md), atomically")
      .def("__repr__", [](const PyRoadmap& r) {
        return "<rsec.Roadmap " + r.stored.info.generator + " on " + r.stored.info.scenario + ": " +
               std::to_string(r.g().vertexCount()) + " vertices, " + std::to_string(r.g().edgeCount()) + " edges>";
      });

  m.def("load", [](const std::string& path) { return PyRoadmap{loadRoadmap(path)}; }, py::arg("path"),
        "Read an rsec HDF5 roadmap (every dataset checked)");
  m.def("from_arrays", &fromArrays, py::arg("scenario"), py::arg("states"), py::arg("edges"),
        "An original roadmap of the scenario from (N, 7) states and (M, 2) edges");
  m.def("generate", &generate, py::arg("scenario"), py::arg("vertices") = 5000, py::arg("seed") = 1,
        py::arg("k") = py::none(), py::arg("planner") = "rsec", py::arg("progress") = py::none(),
        "A PRM* roadmap of a scenario (a built-in name or a .cfg path): planner 'rsec' (parallel, k-nearest) or "
        "'ompl-prmstar' (OMPL's own PRMstar); progress(stage, done, total) is called as it runs");
  m.def("sparsify", &sparsify, py::arg("roadmap"), py::arg("method") = "rsec", py::arg("progress") = py::none(),
        "Sparsify with a registered method (rsec, spanner, hybrid, relaxed, greedy_spanner, spars2); its settings "
        "as keywords, named as `rsec sparsify` takes them (drift=0.04, heuristic='deg_sum', k=3, ...)");
  m.def("repair", &repair, py::arg("original"), py::arg("sparse"), py::arg("stretch") = 1.5, py::arg("queries") = 0,
        py::arg("progress") = py::none(),
        "The global stretch repair alone on rsec's (or relaxed's) contraction of `original`, as `rsec repair`: the "
        "roadmap sparsify(original, repair_stretch=stretch, repair_queries=queries, ...) gives, in seconds");
  m.def("evaluate", &evaluate, py::arg("original"), py::arg("sparse"), py::arg("queries") = 150,
        py::arg("connectivity") = 1000, py::arg("seed") = 1, py::arg("simplify") = false,
        "Compare a sparse roadmap with its original as `rsec evaluate --json` does; a dict");
  m.def("plan", &plan, py::arg("roadmap"), py::arg("start") = py::none(), py::arg("goal") = py::none(),
        py::arg("simplify") = false, py::arg("seed") = 1,
        "A path from start to goal (default: the scenario's) as a (K, 7) array, or None when there is none");
}

}  // namespace rsec::python
