#pragma once
// Roadmap files as OMPL itself writes them (PlannerDataStorage archives and
// printGraphML), made by OMPL's own PRMstar on a scenario, and seeded byte
// mutations of them: the damage that files copied between machines, or cut
// short by a crash during a save, suffer.
#include <gtest/gtest.h>
#include <ompl/base/PlannerDataStorage.h>
#include <ompl/geometric/planners/prm/PRMstar.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <sstream>
#include <string>

#include "rsec/core/ompl/ompl_bridge.h"
#include "rsec/core/world/scenario.h"
#include "rsec/io/scenario_file.h"

namespace rsec::test {

// OMPL's PRMstar grown to `milestones` vertices on the scenario, its
// PlannerData.
inline void prmStarData(const Scenario& s, unsigned milestones, ompl::base::PlannerData& data) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::geometric::PRMstar planner(data.getSpaceInformation());
  auto pdef = std::make_shared<ompl::base::ProblemDefinition>(data.getSpaceInformation());
  ompl::base::ScopedState<> start(data.getSpaceInformation()), goal(data.getSpaceInformation());
  ompl_bridge::toOmpl(s.start, start.get());
  ompl_bridge::toOmpl(s.goal, goal.get());
  pdef->setStartAndGoalStates(start, goal);
  planner.setProblemDefinition(pdef);
  planner.setup();
  planner.solve(ompl::base::PlannerTerminationCondition([&] { return planner.milestoneCount() >= milestones; }));
  planner.getPlannerData(data);
  data.decoupleFromPlanner();  // the planner's states die with it
}

// The archive PlannerDataStorage::store writes of OMPL's PRMstar roadmap, and its GraphML.
struct OmplFiles {
  std::string archive, graphml;
};
inline OmplFiles prmStarFiles(const Scenario& s, unsigned milestones) {
  ompl::base::PlannerData data(ompl_bridge::omplSpaceFor(s));
  prmStarData(s, milestones, data);
  std::ostringstream archive, graphml;
  ompl::base::PlannerDataStorage().store(data, archive);
  data.printGraphML(graphml);
  return {archive.str(), graphml.str()};
}

// A test suite on the built-in easy scenario with OMPL PRMstar's files of 60 vertices.
class EasyOmplFiles : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = std::make_unique<Scenario>(loadScenario("easy"));
    files_ = std::make_unique<OmplFiles>(prmStarFiles(*scenario_, 60));
  }
  static void TearDownTestSuite() { files_.reset(), scenario_.reset(); }
  static inline std::unique_ptr<Scenario> scenario_;
  static inline std::unique_ptr<OmplFiles> files_;
};

// One seeded mutation of `bytes`: bit flips, a run inserted or deleted, a cut,
// a large count or an extreme double written over 8 bytes, or one byte set.
inline std::string mutated(std::string bytes, std::mt19937_64& rng) {
  if (bytes.empty()) return bytes;
  const auto below = [&](std::size_t n) { return static_cast<std::size_t>(rng() % std::max<std::size_t>(n, 1)); };
  const auto put = [&](const auto& value) {
    if (bytes.size() >= sizeof value) std::memcpy(&bytes[below(bytes.size() - sizeof value + 1)], &value, sizeof value);
  };
  switch (rng() % 7) {
    case 0:
      for (std::size_t i = 1 + below(8); i > 0; --i) bytes[below(bytes.size())] ^= static_cast<char>(1 << below(8));
      break;
    case 1: {
      std::string run(1 + below(64), '\0');
      for (char& c : run) c = static_cast<char>(rng());
      bytes.insert(below(bytes.size() + 1), run);
      break;
    }
    case 2: bytes.erase(below(bytes.size()), 1 + below(64)); break;
    case 3: bytes.resize(below(bytes.size())); break;
    case 4: {
      constexpr std::uint64_t kCounts[] = {1ULL << 32, 1ULL << 40, 1ULL << 63, 1000000000, ~0ULL};
      put(kCounts[below(std::size(kCounts))]);
      break;
    }
    case 5: {
      const double kDoubles[] = {std::nan(""), 1e308, -1e308, INFINITY};
      put(kDoubles[below(std::size(kDoubles))]);
      break;
    }
    default: bytes[below(bytes.size())] = static_cast<char>(rng());
  }
  return bytes;
}

}  // namespace rsec::test
