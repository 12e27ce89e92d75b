#pragma once
// One sparsification method: an entry of the registry (registry.h), run by
// name by `rsec sparsify`, `rsec batch`, the Python module and any C++ user
// of the installed rsec::sparsify. A method is declared over its own
// settings struct S (MethodSpec<S>: its parameters, param.h, and its run);
// a Method holds it type-erased, and a Settings value is an S, with the
// settings of the stages, together with its Method. Adding a method is one
// folder under sparsify/ and one line in registry.cpp.
//
// The stages (stages.h) follow any contracting method: a Method whose
// vertices are contractions takes their parameters too and runs them after
// the method's own run.
#include <algorithm>
#include <any>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "rsec/core/base/executor.h"
#include "rsec/core/base/progress.h"
#include "rsec/core/graph/roadmap.h"
#include "rsec/core/contraction/rsec.h"
#include "rsec/core/world/scenario.h"
#include "rsec/sparsify/figures.h"
#include "rsec/sparsify/param.h"
#include "rsec/sparsify/stages.h"

namespace rsec::sparsify {

// What a method's output vertices are.
enum class VertexKind {
  Contracts,  // contractions of the input's (their ancestors; a drift bound holds)
  Keeps,      // the input's own
  Makes,      // its own originals (it reads no input roadmap)
};

// What a run gives back; G: Roadmap, or a robot's JointRoadmap.
template <class G>
struct BasicResult {
  G roadmap;
  Figures stats = {};                                   // the method's and its stages' figures
  nlohmann::json facts = nlohmann::json::object();      // recorded with the settings (hybrid: spanner_edges)
  std::uint64_t collision_checks = 0, distance_queries = 0;
  double seconds = 0;
  // What the stages measure against when not the method's input (the hybrid:
  // the spanner's output, where its contraction starts); set only when asked.
  std::optional<G> stage_reference = std::nullopt;
};
using Result = BasicResult<Roadmap>;
using JointResult = BasicResult<JointRoadmap>;

// Where a run works, and who watches it; Sc: Scenario or RobotScenario.
template <class Sc>
struct BasicRunContext {
  const Sc& scenario;
  const Executor& executor;
  ProgressFn progress = {};
  BasicAttemptObserver<typename Sc::Roadmap> observe = {};  // the contracting methods' attempts
  bool wants_stage_reference = false;  // set by Method::run when a stage will run
};
using RunContext = BasicRunContext<Scenario>;
using JointRunContext = BasicRunContext<RobotScenario>;

template <typename S>
struct MethodSpec {
  std::string name;     // --method, --methods, job ids, the output's generator attribute
  std::string summary;  // for --help
  VertexKind vertices;
  S defaults{};
  std::vector<ParamOf<S>> params;
  std::function<Result(const S&, Roadmap, const RunContext&)> run;
  // The same in a robot's joint space; none: the method takes rigid bodies only.
  std::function<JointResult(const S&, JointRoadmap, const JointRunContext&)> run_joint = {};
  // A note for the user before a run (empty: none), e.g. that a k is clamped.
  std::function<std::string(const S&, const RoadmapGraph& input)> note = {};
  // Whether `rsec repair` may run the stretch repair on a stored output
  // later: only where the stages measure against the method's input.
  bool repairs_later = true;
};

class Method;

// The settings of one method, of the method's own type, and of its stages.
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
  StageSettings stages_;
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
    Range range;
  };

  template <typename S>
  explicit Method(MethodSpec<S> spec);

  const std::string& name() const { return name_; }
  const std::string& summary() const { return summary_; }
  VertexKind vertices() const { return vertices_; }
  // Its own parameters, then its stages'.
  const std::vector<ParamInfo>& params() const { return params_; }
  bool has(const std::string& param) const;
  bool repairsLater() const { return repairs_later_; }

  Settings defaults() const { return {this, defaults_}; }
  // SettingsError for a parameter the method does not have, or a bad value.
  void set(Settings& s, const std::string& param, const std::string& text) const;
  std::optional<nlohmann::json> value(const Settings& s, const std::string& param) const;  // nothing: unset
  std::optional<std::string> text(const Settings& s, const std::string& param) const;      // as ids print it
  // {"method": name, and each recorded parameter that is set}.
  nlohmann::json toJson(const Settings& s) const;
  // The recorded parameters a record holds, over the defaults (SettingsError naming a bad one).
  Settings fromJson(const nlohmann::json& j) const;
  void validate(const Settings& s) const;  // SettingsError naming the field
  // Validates first, then runs the method and its stages, timed. In a
  // robot's joint space a SettingsError names a method that takes rigid bodies only.
  Result run(const Settings& s, Roadmap input, const RunContext& context) const;
  JointResult run(const Settings& s, JointRoadmap input, const JointRunContext& context) const;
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

 private:
  struct Erased;
  template <class G, class Sc>
  BasicResult<G> runWithStages(const Settings& s, G input, const BasicRunContext<Sc>& context) const;
  [[noreturn]] void refuseRobots() const;
  bool hasStages() const { return vertices_ == VertexKind::Contracts; }
  std::string name_, summary_;
  VertexKind vertices_;
  bool repairs_later_;
  std::vector<ParamInfo> params_;
  std::any defaults_;
  std::shared_ptr<const Erased> erased_;
};

// --- implementation of the type erasure ---

namespace detail {

// The declared parameters as ParamInfo, with their command-line spelling.
template <typename S>
void describe(const std::vector<ParamOf<S>>& params, std::vector<Method::ParamInfo>& out) {
  for (const auto& p : params) {
    std::string option = p.option.empty() ? p.name : p.option;
    std::replace(option.begin(), option.end(), '_', '-');
    out.push_back({p.name, p.help, p.choices, p.recorded, p.short_option, "--" + option, p.type_name, p.range});
  }
}

template <typename S>
const ParamOf<S>* find(const std::vector<ParamOf<S>>& params, const std::string& name) {
  for (const auto& p : params)
    if (p.name == name) return &p;
  return nullptr;
}

// SettingsError when a number lies outside the parameter's range.
template <typename S>
void requireInRange(const ParamOf<S>& p, const S& s) {
  const auto j = p.get(s);
  if (j && j->is_number() && !p.range.holds(j->template get<double>()))
    throw SettingsError(p.name + ": " + j->dump() + " is outside " + p.range.text());
}

}  // namespace detail

struct Method::Erased {
  std::function<bool(const std::string&)> has;
  std::function<void(std::any&, const std::string&, const std::string&)> set;
  std::function<std::optional<nlohmann::json>(const std::any&, const std::string&, bool recorded_only)> get;
  std::function<void(std::any&, const std::string&, const nlohmann::json&)> read;
  std::function<void(const std::any&)> validate;
  std::function<Result(const std::any&, Roadmap, const RunContext&)> run;
  std::function<JointResult(const std::any&, JointRoadmap, const JointRunContext&)> run_joint;  // may be empty
  std::function<std::string(const std::any&, const RoadmapGraph&)> note;
};

template <typename S>
Method::Method(MethodSpec<S> spec)
    : name_(spec.name),
      summary_(spec.summary),
      vertices_(spec.vertices),
      repairs_later_(spec.repairs_later),
      defaults_(spec.defaults) {
  detail::describe(spec.params, params_);
  if (hasStages()) detail::describe(stageParams(), params_);
  auto shared = std::make_shared<const MethodSpec<S>>(std::move(spec));
  Erased e;
  e.has = [shared](const std::string& name) { return detail::find(shared->params, name) != nullptr; };
  e.set = [shared](std::any& a, const std::string& name, const std::string& text) {
    const ParamOf<S>& p = *detail::find(shared->params, name);
    S& s = std::any_cast<S&>(a);
    p.set(s, text);
    detail::requireInRange(p, s);
  };
  e.get = [shared](const std::any& a, const std::string& name, bool recorded_only) -> std::optional<nlohmann::json> {
    const ParamOf<S>& p = *detail::find(shared->params, name);
    const S& s = std::any_cast<const S&>(a);
    if (recorded_only && (!p.recorded || !p.recorded_when(s))) return std::nullopt;
    return p.get(s);
  };
  e.read = [shared](std::any& a, const std::string& name, const nlohmann::json& j) {
    const ParamOf<S>& p = *detail::find(shared->params, name);
    S& s = std::any_cast<S&>(a);
    p.read(s, j);
    detail::requireInRange(p, s);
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
  erased_ = std::make_shared<const Erased>(std::move(e));
}

}  // namespace rsec::sparsify
