#include "rsec/sparsify/method.h"

#include <cmath>
#include <cstdio>

#include "rsec/core/base/settings_error.h"
#include "rsec/core/base/stopwatch.h"
#include "rsec/sparsify/registry.h"

namespace rsec::sparsify {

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

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", x);
  return text;
}

const ParamOf<StageSettings>* stageParam(const std::string& name) { return detail::find(stageParams(), name); }

}  // namespace

bool Range::holds(double x) const {
  if (low && (low_open ? !(x > *low) : !(x >= *low))) return false;
  if (high && (high_open ? !(x < *high) : !(x <= *high))) return false;
  return true;
}

std::string Range::text() const {
  if (low && high)
    return std::string(low_open ? "(" : "[") + number(*low) + ", " + number(*high) + (high_open ? ")" : "]");
  if (low) return (low_open ? "> " : ">= ") + number(*low);
  if (high) return (high_open ? "< " : "<= ") + number(*high);
  return {};
}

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
  if (erased_->has(param)) return erased_->set(s.value_, param, text);
  const ParamOf<StageSettings>& p = *stageParam(param);
  p.set(s.stages_, text);
  detail::requireInRange(p, s.stages_);
}

std::optional<nlohmann::json> Method::value(const Settings& s, const std::string& param) const {
  if (!has(param)) return std::nullopt;
  if (erased_->has(param)) return erased_->get(s.value_, param, false);
  return stageParam(param)->get(s.stages_);
}

std::optional<std::string> Method::text(const Settings& s, const std::string& param) const {
  const auto j = value(s, param);
  return j ? std::optional(plain(*j)) : std::nullopt;
}

nlohmann::json Method::toJson(const Settings& s) const {
  nlohmann::json j{{"method", name_}};
  for (const auto& p : params_) {
    std::optional<nlohmann::json> recorded;
    if (erased_->has(p.name)) recorded = erased_->get(s.value_, p.name, true);
    else if (const auto& sp = *stageParam(p.name); sp.recorded_when(s.stages_)) recorded = sp.get(s.stages_);
    if (recorded) j[p.name] = *recorded;
  }
  return j;
}

Settings Method::fromJson(const nlohmann::json& j) const {
  Settings s = defaults();
  for (const auto& p : params_) {
    if (!p.recorded || !j.contains(p.name)) continue;
    if (erased_->has(p.name)) {
      erased_->read(s.value_, p.name, j[p.name]);
    } else {
      const ParamOf<StageSettings>& sp = *stageParam(p.name);
      sp.read(s.stages_, j[p.name]);
      detail::requireInRange(sp, s.stages_);
    }
  }
  return s;
}

void Method::validate(const Settings& s) const {
  erased_->validate(s.value_);
  s.stages_.validate();
}

bool Method::takesRobots() const { return erased_->run_joint != nullptr; }

void Method::refuseRobots() const {
  std::string names;
  for (const Method& m : methods())
    if (m.takes<RobotScenario>()) names += (names.empty() ? "" : ", ") + m.name();
  throw SettingsError("method: " + name_ + " takes a rigid body's roadmap so far; a robot's takes " + names);
}

// The method, then its stages against what its contraction started from,
// timed together.
template <class G, class Sc>
BasicResult<G> Method::runWithStages(const Settings& s, G input, const BasicRunContext<Sc>& context) const {
  validate(s);
  const Stopwatch clock;
  const bool staged = hasStages() && s.stages_.any();
  const std::optional<G> input_copy = staged ? std::optional<G>(input) : std::nullopt;
  BasicRunContext<Sc> c = context;
  c.wants_stage_reference = staged;
  BasicResult<G> out = [&] {
    if constexpr (std::is_same_v<G, Roadmap>) return erased_->run(s.value_, std::move(input), c);
    else return erased_->run_joint(s.value_, std::move(input), c);
  }();
  if (staged) {
    const G& reference = out.stage_reference ? *out.stage_reference : *input_copy;
    const auto seed = value(s, "seed");
    StageOutcome stages;
    out.roadmap = runStages(s.stages_, context.scenario, reference, std::move(out.roadmap), context.executor,
                            context.progress, seed ? seed->template get<std::uint64_t>() : 1, stages);
    out.stats.parts.insert(out.stats.parts.end(), stages.figures.parts.begin(), stages.figures.parts.end());
    out.collision_checks += stages.collision_checks;
    out.stage_reference.reset();
  }
  out.seconds = clock.seconds();
  return out;
}

Result Method::run(const Settings& s, Roadmap input, const RunContext& context) const {
  return runWithStages(s, std::move(input), context);
}

JointResult Method::run(const Settings& s, JointRoadmap input, const JointRunContext& context) const {
  requireKind<RobotScenario>();
  return runWithStages(s, std::move(input), context);
}

std::string Method::note(const Settings& s, const RoadmapGraph& input) const { return erased_->note(s.value_, input); }

}  // namespace rsec::sparsify
