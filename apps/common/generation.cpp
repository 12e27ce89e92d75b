#include "common/generation.h"

#include <cstdio>

#include "common/json_records.h"
#include "rsec/core/base/enum_names.h"
#include "rsec/core/base/settings_error.h"
#include "rsec/core/ompl/ompl_prm_star.h"

namespace rsec::app {

namespace {

constexpr NameTable<Generator, 2> kGeneratorNames{{{Generator::Rsec, "rsec"}, {Generator::OmplPrmStar, "ompl"}}};

OmplPrmStarSettings omplSettingsOf(const PrmSettings& prm, const OmplPhases& phases) {
  OmplPrmStarSettings s;
  s.vertices = prm.vertices;
  s.seed = prm.seed;
  s.k = prm.k;
  s.growth_checks = phases.growth_checks;
  s.expansion_checks = phases.expansion_checks;
  return s;
}

}  // namespace

template <class Sc>
BasicGenerated<typename Sc::Roadmap> rsecPrmStar(const Sc& scenario, const PrmSettings& settings,
                                                 const Executor& executor, const ProgressFn& progress) {
  BasicPrmStar<Sc> prm(scenario, settings, executor);
  BasicGenerated<typename Sc::Roadmap> out{prm.build(progress), generatorAttribute(Generator::Rsec),
                                           generatorParameters(Generator::Rsec, settings, scenario.space.dimension()),
                                           0, 0, 0, {}};
  const auto& st = prm.stats();
  out.seconds = st.seconds, out.collision_checks = st.collision_checks, out.distance_queries = st.distance_queries;
  char text[200];
  std::snprintf(text, sizeof text, "of %zu candidates, distance queries %llu (certificates %s), nearest neighbours %.2f s",
                st.candidate_edges, static_cast<unsigned long long>(st.distance_queries),
                prm.planner().certificates().enabled ? "on" : "off", st.nearest_seconds);
  out.summary = text;
  return out;
}

template Generated rsecPrmStar(const Scenario&, const PrmSettings&, const Executor&, const ProgressFn&);
template BasicGenerated<JointRoadmap> rsecPrmStar(const RobotScenario&, const PrmSettings&, const Executor&,
                                                  const ProgressFn&);

namespace {

template <class Sc>
BasicGenerated<typename Sc::Roadmap> omplPrmStar(const Sc& scenario, const PrmSettings& prm, const OmplPhases& phases,
                                                 const ProgressFn& progress) {
  OmplPrmStarStats st;
  const auto settings = omplSettingsOf(prm, phases);
  BasicGenerated<typename Sc::Roadmap> out{
      omplPrmStarRoadmap(scenario, settings, &st, progress), generatorAttribute(Generator::OmplPrmStar),
      generatorParameters(Generator::OmplPrmStar, prm, scenario.space.dimension(), phases), 0, 0, 0, {}};
  out.seconds = st.seconds, out.collision_checks = st.collision_checks;
  out.summary = std::string(settings.k ? "OMPL's og::PRM, k " + std::to_string(*settings.k) : "OMPL's og::PRMstar") +
                ", " + std::to_string(st.expanded_vertices) + " vertices from its expansion phases";
  return out;
}

}  // namespace

std::string toString(Generator g) { return nameOf(kGeneratorNames, g); }
Generator parseGenerator(const std::string& s) { return parseName(kGeneratorNames, s, "generator"); }
std::vector<std::string> generatorNames() { return namesOf(kGeneratorNames); }

nlohmann::json generatorParameters(Generator generator, const PrmSettings& prm, int dof, const OmplPhases& phases) {
  if (generator == Generator::Rsec) return toJson(prm, dof);
  const auto s = omplSettingsOf(prm, phases);
  nlohmann::json j{{"planner", s.k ? "ompl-prm" : "ompl-prmstar"},
                   {"vertices", s.vertices},
                   {"seed", s.seed},
                   {"growth_checks", s.growth_checks},
                   {"expansion_checks", s.expansion_checks}};
  if (s.k) j["k"] = *s.k;
  return j;
}

std::string generatorAttribute(Generator generator) { return generator == Generator::Rsec ? "prm_star" : "ompl_prmstar"; }

void OmplPhases::validate(Generator generator) const {
  if (generator != Generator::OmplPrmStar && *this != OmplPhases{})
    throw SettingsError("growth_checks, expansion_checks (--growth-checks, --expansion-checks): only with the ompl "
                        "generator");
  if (growth_checks == 0) throw SettingsError("growth_checks (--growth-checks): must be at least 1");
  if (expansion_checks == 0) throw SettingsError("expansion_checks (--expansion-checks): must be at least 1");
}

template <class Sc>
BasicGenerated<typename Sc::Roadmap> generateRoadmap(Generator generator, const Sc& scenario, const PrmSettings& prm,
                                                     const Executor& executor, const ProgressFn& progress,
                                                     const OmplPhases& phases) {
  prm.validate();
  phases.validate(generator);
  return generator == Generator::Rsec ? rsecPrmStar(scenario, prm, executor, progress)
                                      : omplPrmStar(scenario, prm, phases, progress);
}

template Generated generateRoadmap(Generator, const Scenario&, const PrmSettings&, const Executor&, const ProgressFn&,
                                   const OmplPhases&);
template BasicGenerated<JointRoadmap> generateRoadmap(Generator, const RobotScenario&, const PrmSettings&,
                                                      const Executor&, const ProgressFn&, const OmplPhases&);

}  // namespace rsec::app
