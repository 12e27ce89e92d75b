#pragma once
// One sparsification method: an entry of the registry (registry.cpp) that
// `rsec sparsify` and `rsec batch` both run, and from which everything
// method-specific outside core is derived: the command-line options and
// their help, the batch's methods, sweeps and job ids, the JSON a result
// records of its settings, the series names of the tables and plots.
//
// An entry is declared over the method's own settings struct S
// (MethodSpec<S>); a Method holds it type-erased, and a Settings value is an
// S together with its Method. Adding a method is a core file pair (the
// algorithm and S) and one MethodSpec in registry.cpp.
#include <algorithm>
#include <any>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "param.h"
#include "rsec/core/executor.h"
#include "rsec/core/progress.h"
#include "rsec/core/roadmap.h"
#include "rsec/core/rsec.h"
#include "rsec/core/scenario.h"
#include "rsec/io/roadmap_h5.h"

namespace rsec::app {

// What a method's output vertices are.
enum class VertexKind {
  Contracts,  // contractions of the input's (their ancestors; a drift bound holds)
  Keeps,      // the input's own
  Makes,      // its own originals (it reads no input roadmap)
};

// What a run gives back; G: Roadmap, or a robot's JointRoadmap.
template <class G>
struct BasicSparsified {
  G roadmap;
  std::optional<RsecStats> rsec = std::nullopt;         // the contracting methods' loop figures
  nlohmann::json facts = nlohmann::json::object();      // recorded with the settings (hybrid: spanner_edges)
  nlohmann::json counters = nlohmann::json::object();   // a job file's counters (attempts, samples, ...)
  std::uint64_t collision_checks = 0, distance_queries = 0;
  double seconds = 0;
};
using Sparsified = BasicSparsified<Roadmap>;
using JointSparsified = BasicSparsified<JointRoadmap>;

// Where a run works, and who watches it; Sc: Scenario or RobotScenario.
template <class Sc>
struct BasicRunContext {
  const Sc& scenario;
  const Executor& executor;
  ProgressFn progress = {};
  BasicAttemptObserver<typename Sc::Roadmap> observe = {};  // the contracting methods' attempts
};
using RunContext = BasicRunContext<Scenario>;
using JointRunContext = BasicRunContext<RobotScenario>;

// One axis of a method's batch sweep: a parameter that takes each of a batch
// option's values in turn (a batch runs every combination of its axes).
struct Axis {
  std::string param;                  // the method's parameter it sets
  std::string option;                 // the batch option, e.g. "drifts" (--drifts)
  std::vector<std::string> values;    // the option's default (empty: the parameter keeps its default)
  std::string help;                   // the option's help
  std::optional<std::string> id;      // its part of a job id: "-" + prefix + value ("d" -> -d0.04); nothing: none
  std::optional<std::string> series;  // its part of the series name: " " + prefix + value ("k=" -> " k=2")
  bool along = false;                 // the curve's variable (drift, k, delta)
  bool omit_default = false;          // no id or series part while it has the parameter's default
};

// What a method's cost model knows of the roadmap it will run on.
struct CostInputs {
  double vertices = 0, k = 0;
  double generate_checks = 0;  // the estimated collision checks of building it by PRM*
};

template <typename S>
struct MethodSpec {
  std::string name;     // --method, --methods, job ids, the output's generator attribute
  std::string summary;  // for --help
  VertexKind vertices;
  S defaults{};
  std::vector<ParamOf<S>> params;
  std::function<Sparsified(const S&, Roadmap, const RunContext&)> run;
  // The same in a robot's joint space; none: the method takes rigid bodies only.
  std::function<JointSparsified(const S&, JointRoadmap, const JointRunContext&)> run_joint = {};
  std::vector<Axis> sweep;  // empty: not a batch method
  std::string series;       // the curve's name in tables and plots
  // A note for the user before a run (empty: none), e.g. that a k is clamped.
  std::function<std::string(const S&, const RoadmapGraph& input)> note = {};
  // Its estimated collision checks (the batch's cost model; none: negligible).
  std::function<double(const S&, const CostInputs&)> cost = {};
};

class Method;

// The settings of one method, of the method's own type.
class Settings {
 public:
  const Method& method() const { return *method_; }
  // The settings as S, or nothing when the method's settings are of another type.
  template <typename S>
  const S* as() const {
    return std::any_cast<S>(&value_);
  }

 private:
  friend class Method;
  Settings(const Method* m, std::any v) : method_(m), value_(std::move(v)) {}
  const Method* method_;
  std::any value_;
};

class Method {
 public:
  struct ParamInfo {
    std::string name, help;
    std::vector<std::string> choices;
    bool recorded;
    std::string short_option;
    std::string option;     // --spelling on the command line
    std::string type_name;  // FLOAT, UINT or NAME
  };

  template <typename S>
  explicit Method(MethodSpec<S> spec);

  const std::string& name() const { return name_; }
  const std::string& summary() const { return summary_; }
  VertexKind vertices() const { return vertices_; }
  const std::vector<ParamInfo>& params() const { return params_; }
  bool has(const std::string& param) const;
  const std::vector<Axis>& sweep() const { return sweep_; }

  Settings defaults() const { return {this, defaults_}; }
  // SettingsError for a parameter the method does not have, or a bad value.
  void set(Settings& s, const std::string& param, const std::string& text) const;
  std::optional<std::string> text(const Settings& s, const std::string& param) const;  // nothing: unset
  // {"method": name, and each recorded parameter that is set}.
  nlohmann::json toJson(const Settings& s) const;
  // The recorded parameters a record holds, over the defaults (SettingsError naming a bad one).
  Settings fromJson(const nlohmann::json& j) const;
  void validate(const Settings& s) const;  // SettingsError naming the field
  // Validates first. In a robot's joint space a SettingsError names a method that takes rigid bodies only.
  Sparsified run(const Settings& s, Roadmap input, const RunContext& context) const;
  JointSparsified run(const Settings& s, JointRoadmap input, const JointRunContext& context) const;
  // Whether it runs in scenarios of the kind (Scenario or RobotScenario).
  template <class Sc>
  bool takes() const {
    return std::is_same_v<Sc, Scenario> || takesRobots();
  }
  bool takesRobots() const;
  // A SettingsError naming the methods that do, unless it runs in scenarios of the kind.
  template <class Sc>
  void requireKind() const {
    if (!takes<Sc>()) refuseRobots();
  }
  std::string note(const Settings& s, const RoadmapGraph& input) const;
  double cost(const Settings& s, const CostInputs& in) const;
  // Its curve in the tables and plots ("hybrid k=2 deg_sum"), and where along it a result lies.
  std::string series(const Settings& s) const;
  double along(const Settings& s) const;

 private:
  struct Erased;
  [[noreturn]] void refuseRobots() const;
  std::string name_, summary_;
  VertexKind vertices_;
  std::vector<ParamInfo> params_;
  std::vector<Axis> sweep_;
  std::string series_;
  std::any defaults_;
  std::shared_ptr<const Erased> erased_;
};

// What the file of a sparsified roadmap records: the method's settings and
// facts, and where its input came from (`input_path`, its info and size).
// Sc: Scenario or RobotScenario; `facts`: the run's (Sparsified::facts).
template <class Sc>
RoadmapInfo sparsifiedInfo(const std::string& input_path, const RoadmapInfo& input, std::size_t input_vertices,
                           std::size_t input_edges, const Sc& scenario, const Settings& s, const nlohmann::json& facts);

// The registry, in its order (the batch's and the help's).
const std::vector<Method>& methods();
// SettingsError listing the names.
const Method& methodNamed(const std::string& name);
std::vector<std::string> methodNames();
// The two the paper's tables are about.
const Method& rsecMethod();
const Method& spannerMethod();

// --- implementation of the type erasure ---

struct Method::Erased {
  std::function<void(std::any&, const std::string&, const std::string&)> set;
  std::function<std::optional<nlohmann::json>(const std::any&, const std::string&, bool recorded_only)> get;
  std::function<void(std::any&, const std::string&, const nlohmann::json&)> read;
  std::function<void(const std::any&)> validate;
  std::function<Sparsified(const std::any&, Roadmap, const RunContext&)> run;
  std::function<JointSparsified(const std::any&, JointRoadmap, const JointRunContext&)> run_joint;  // may be empty
  std::function<std::string(const std::any&, const RoadmapGraph&)> note;
  std::function<double(const std::any&, const CostInputs&)> cost;
};

template <typename S>
Method::Method(MethodSpec<S> spec)
    : name_(spec.name),
      summary_(spec.summary),
      vertices_(spec.vertices),
      sweep_(spec.sweep),
      series_(spec.series),
      defaults_(spec.defaults) {
  for (const auto& p : spec.params) {
    std::string option = p.option.empty() ? p.name : p.option;
    std::replace(option.begin(), option.end(), '_', '-');
    params_.push_back({p.name, p.help, p.choices, p.recorded, p.short_option, "--" + option, p.type_name});
  }
  auto shared = std::make_shared<const MethodSpec<S>>(std::move(spec));
  const auto find = [shared](const std::string& name) -> const ParamOf<S>* {
    for (const auto& p : shared->params)
      if (p.name == name) return &p;
    return nullptr;
  };
  Erased e;
  e.set = [find](std::any& a, const std::string& name, const std::string& text) {
    find(name)->set(std::any_cast<S&>(a), text);
  };
  e.get = [find](const std::any& a, const std::string& name, bool recorded_only) -> std::optional<nlohmann::json> {
    const ParamOf<S>& p = *find(name);
    const S& s = std::any_cast<const S&>(a);
    if (recorded_only && (!p.recorded || !p.recorded_when(s))) return std::nullopt;
    return p.get(s);
  };
  e.read = [find](std::any& a, const std::string& name, const nlohmann::json& j) {
    find(name)->read(std::any_cast<S&>(a), j);
  };
  e.validate = [](const std::any& a) { std::any_cast<const S&>(a).validate(); };
  e.run = [shared](const std::any& a, Roadmap g, const RunContext& c) {
    return shared->run(std::any_cast<const S&>(a), std::move(g), c);
  };
  if (shared->run_joint)
    e.run_joint = [shared](const std::any& a, JointRoadmap g, const JointRunContext& c) {
      return shared->run_joint(std::any_cast<const S&>(a), std::move(g), c);
    };
  e.note = [shared](const std::any& a, const RoadmapGraph& input) {
    return shared->note ? shared->note(std::any_cast<const S&>(a), input) : std::string();
  };
  e.cost = [shared](const std::any& a, const CostInputs& in) {
    return shared->cost ? shared->cost(std::any_cast<const S&>(a), in) : 0.0;
  };
  erased_ = std::make_shared<const Erased>(std::move(e));
}

}  // namespace rsec::app
