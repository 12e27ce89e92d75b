#include "method.h"

#include <cstdio>

#include "common/roadmap_files.h"
#include "rsec/core/settings_error.h"
#include "rsec/core/stopwatch.h"

namespace rsec::app {

namespace {

// A value as the ids and series names print it: numbers as %g, names as they are.
std::string plain(const nlohmann::json& j) {
  if (j.is_string()) return j.get<std::string>();
  if (j.is_number_float()) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", j.get<double>());
    return text;
  }
  return j.dump();
}

}  // namespace

bool Method::has(const std::string& param) const {
  for (const auto& p : params_)
    if (p.name == param) return true;
  return false;
}

void Method::set(Settings& s, const std::string& param, const std::string& text) const {
  if (!has(param)) {
    std::string list;
    for (const auto& p : params_) list += (list.empty() ? "" : ", ") + p.name;
    throw SettingsError(param + ": the " + name_ + " method has no such parameter (it has " + list + ")");
  }
  erased_->set(s.value_, param, text);
}

std::optional<std::string> Method::text(const Settings& s, const std::string& param) const {
  if (!has(param)) return std::nullopt;
  const auto j = erased_->get(s.value_, param, false);
  return j ? std::optional(plain(*j)) : std::nullopt;
}

nlohmann::json Method::toJson(const Settings& s) const {
  nlohmann::json j{{"method", name_}};
  for (const auto& p : params_)
    if (const auto value = erased_->get(s.value_, p.name, true)) j[p.name] = *value;
  return j;
}

Settings Method::fromJson(const nlohmann::json& j) const {
  Settings s = defaults();
  for (const auto& p : params_)
    if (p.recorded && j.contains(p.name)) erased_->read(s.value_, p.name, j[p.name]);
  return s;
}

void Method::validate(const Settings& s) const { erased_->validate(s.value_); }

namespace {

template <class Run, class G, class Context>
auto timedRun(const Run& run, const std::any& settings, G input, const Context& context) {
  const Stopwatch clock;
  auto out = run(settings, std::move(input), context);
  out.seconds = clock.seconds();
  return out;
}

}  // namespace

bool Method::takesRobots() const { return erased_->run_joint != nullptr; }

void Method::refuseRobots() const {
  std::string names;
  for (const Method& m : methods())
    if (m.takes<RobotScenario>()) names += (names.empty() ? "" : ", ") + m.name();
  throw SettingsError("method: " + name_ + " takes a rigid body's roadmap so far; a robot's takes " + names);
}

Sparsified Method::run(const Settings& s, Roadmap input, const RunContext& context) const {
  validate(s);
  return timedRun(erased_->run, s.value_, std::move(input), context);
}

JointSparsified Method::run(const Settings& s, JointRoadmap input, const JointRunContext& context) const {
  requireKind<RobotScenario>();
  validate(s);
  return timedRun(erased_->run_joint, s.value_, std::move(input), context);
}

std::string Method::note(const Settings& s, const RoadmapGraph& input) const { return erased_->note(s.value_, input); }

double Method::cost(const Settings& s, const CostInputs& in) const { return erased_->cost(s.value_, in); }

std::string Method::series(const Settings& s) const {
  std::string out = series_;
  for (const Axis& a : sweep_) {
    if (a.along || !a.series) continue;
    const auto value = text(s, a.param);
    if (!value || (a.omit_default && value == text(defaults(), a.param))) continue;
    out += " " + *a.series + *value;
  }
  return out;
}

double Method::along(const Settings& s) const {
  for (const Axis& a : sweep_)
    if (a.along) {
      const auto j = erased_->get(s.value_, a.param, false);
      return j && j->is_number() ? j->get<double>() : 0.0;
    }
  return 0.0;
}

const Method& methodNamed(const std::string& name) {
  for (const Method& m : methods())
    if (m.name() == name) return m;
  std::string list;
  for (const auto& n : methodNames()) list += (list.empty() ? "" : ", ") + n;
  throw SettingsError("method: unknown '" + name + "' (one of " + list + ")");
}

std::vector<std::string> methodNames() {
  std::vector<std::string> out;
  for (const Method& m : methods()) out.push_back(m.name());
  return out;
}

const Method& rsecMethod() { return methodNamed("rsec"); }
const Method& spannerMethod() { return methodNamed("spanner"); }

template <class Sc>
RoadmapInfo sparsifiedInfo(const std::string& input_path, const RoadmapInfo& input, std::size_t input_vertices,
                           std::size_t input_edges, const Sc& scenario, const Settings& s, const nlohmann::json& facts) {
  nlohmann::json params = s.method().toJson(s);
  params.update(facts);
  params["input"] = input_path;
  params["input_generator"] = input.generator;
  params["input_vertices"] = input_vertices;  // for `rsec roadmap info`'s compression
  params["input_edges"] = input_edges;
  const std::uint64_t seed = params.value("seed", std::uint64_t{0});
  return roadmapInfo(input.scenario, scenario, s.method().name(), params.dump(), seed);
}

template RoadmapInfo sparsifiedInfo(const std::string&, const RoadmapInfo&, std::size_t, std::size_t, const Scenario&,
                                    const Settings&, const nlohmann::json&);
template RoadmapInfo sparsifiedInfo(const std::string&, const RoadmapInfo&, std::size_t, std::size_t,
                                    const RobotScenario&, const Settings&, const nlohmann::json&);

}  // namespace rsec::app
