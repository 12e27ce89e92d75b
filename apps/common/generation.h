#pragma once
// How an original roadmap is built: rsec's parallel PRM* (k-nearest, or
// OMPL PRMstar's growth rule), or OMPL's own PRMstar (og::PRMstar, growing
// and expanding, core/ompl/ompl_prm_star.h). `rsec generate` and the batch
// build them here, and record in the file which one made it.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rsec/core/base/executor.h"
#include "rsec/core/ompl/ompl_prm_star.h"
#include "rsec/core/prm/prm_star.h"
#include "rsec/core/base/progress.h"

namespace rsec::app {

enum class Generator { Rsec, OmplPrmStar };
std::string toString(Generator g);              // "rsec", "ompl" (--generator)
Generator parseGenerator(const std::string& s);  // SettingsError listing the names
std::vector<std::string> generatorNames();

// How OMPL's PRMstar alternates growth and expansion here: by collision
// checks rather than time, so that a seed fixes the roadmap. OMPL's timed
// solve() makes 2.5 to 14.9 growth checks per expansion check, by scene,
// run and machine (docs/OMPL.md); the defaults make 3.
struct OmplPhases {
  std::uint64_t growth_checks = OmplPrmStarSettings{}.growth_checks;
  std::uint64_t expansion_checks = OmplPrmStarSettings{}.expansion_checks;
  bool operator==(const OmplPhases&) const = default;
  // SettingsError, naming the options, for a budget of 0 or for budgets
  // given to a generator other than OMPL's.
  void validate(Generator generator) const;
};

template <class G>
struct BasicGenerated {
  G roadmap;
  std::string generator;     // the file's generator attribute: prm_star or ompl_prmstar
  nlohmann::json parameters;  // what the file records of how it was made
  double seconds = 0;
  std::uint64_t collision_checks = 0, distance_queries = 0;
  std::string summary;  // for the command's summary line
};
using Generated = BasicGenerated<Roadmap>;

// `prm`: vertices and seed for both; k, radius, connection and certificates
// for rsec's own; for OMPL's a k given (not PRM*'s) makes it og::PRM with
// that k, and `phases` its phase budgets. Sc: Scenario or RobotScenario.
template <class Sc>
BasicGenerated<typename Sc::Roadmap> generateRoadmap(Generator generator, const Sc& scenario, const PrmSettings& prm,
                                                     const Executor& executor, const ProgressFn& progress = {},
                                                     const OmplPhases& phases = {});
// rsec's own PRM* alone.
template <class Sc>
BasicGenerated<typename Sc::Roadmap> rsecPrmStar(const Sc& scenario, const PrmSettings& settings,
                                                 const Executor& executor, const ProgressFn& progress = {});
// What the file of such a roadmap records as its parameters (known before it
// is built: the batch's cache checks it); `dof`: the space's, for PRM*'s k.
nlohmann::json generatorParameters(Generator generator, const PrmSettings& prm, int dof = SE3Space::kDof,
                                   const OmplPhases& phases = {});
// The generator attribute of its file.
std::string generatorAttribute(Generator generator);

}  // namespace rsec::app
