// Roadmaps to and from OMPL, with OMPL's own classes on the other side:
// PlannerDataStorage reads what `rsec export` writes and seeds og::PRM, which
// then solves queries on it; a roadmap made by og::PRMstar goes through
// `rsec import`, `sparsify` and `export` and back into OMPL.
#include <gtest/gtest.h>

#include <cstdio>
#include <optional>
#include <nlohmann/json.hpp>
#include <ompl/base/PlannerDataStorage.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>

#include "command.h"
#include "files.h"
#include "rsec/core/evaluation/evaluation.h"
#include "rsec/core/base/executor.h"
#include "rsec/core/ompl/ompl_bridge.h"
#include "rsec/core/graph/path_search.h"
#include "rsec/core/graph/roadmap_check.h"
#include "rsec/io/ompl_files.h"
#include "rsec/io/roadmap_h5.h"
#include "rsec/io/scenario_file.h"

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using rsec::test::runRsec;

// PRM's own milestones allowed to a seeded PRM that should solve "at once":
// the start, the goal and a few more it grows while its other thread looks
// for a path (more on a busy machine, where that thread may wait its turn).
constexpr std::size_t kAtOnce = 100;

// A start/goal query as an OMPL problem (Sc: Scenario or RobotScenario, as below).
template <class Sc>
ob::ProblemDefinitionPtr omplQuery(const ob::SpaceInformationPtr& si, const typename Sc::State& from,
                                   const typename Sc::State& to) {
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(si), goal(si);
  rsec::ompl_bridge::toOmpl(from, start.get());
  rsec::ompl_bridge::toOmpl(to, goal.get());
  pdef->setStartAndGoalStates(start, goal);
  return pdef;
}

// OMPL's PRM on the scenario, seeded with an exported archive, asked from
// `from` to `to`: the length of its valid path when it solves before it has
// grown `growth` milestones of its own (a budget of work, not of time), else
// nothing. `loaded` is what it read from the archive.
struct Loaded {
  std::size_t milestones = 0, edges = 0;  // edges as OMPL stores them, each both ways
};
template <class Sc>
std::optional<double> prmSolvesWith(const Sc& s, const std::string& archive, const typename Sc::State& from,
                                    const typename Sc::State& to, Loaded& loaded, std::size_t growth) {
  rsec::ompl_bridge::reseedOmpl(1);
  const ob::SpaceInformationPtr si = rsec::ompl_bridge::omplSpaceFor(s);
  ob::PlannerData data(si);
  ob::PlannerDataStorage().load(archive.c_str(), data);
  og::PRM prm(data);
  loaded = {prm.milestoneCount(), data.numEdges()};
  const ob::ProblemDefinitionPtr pdef = omplQuery<Sc>(si, from, to);
  prm.setProblemDefinition(pdef);
  prm.setup();
  const std::size_t budget = loaded.milestones + growth;
  try {
    if (prm.solve(ob::PlannerTerminationCondition([&] { return prm.milestoneCount() >= budget; })) !=
        ob::PlannerStatus::EXACT_SOLUTION)
      return std::nullopt;
  } catch (const ompl::Exception& e) {  // "Could not find solution path": ompl#1112 on a disconnected roadmap
    ADD_FAILURE() << e.what();
    return std::nullopt;
  }
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  if (!path->check()) return std::nullopt;
  return path->length();
}

// OMPL 1.5's PRM merges a loaded roadmap's components (ompl#1112): only a
// connected one means the same to it as to us, so the tests export the largest.
rsec::Roadmap storedRoadmap(const rsec::Scenario&, const std::string& h5) { return rsec::loadRoadmap(h5).roadmap; }
rsec::JointRoadmap storedRoadmap(const rsec::RobotScenario& s, const std::string& h5) {
  return rsec::loadJointRoadmap(h5, s.space).roadmap;
}
template <class Sc>
std::size_t largestComponentSize(const Sc& s, const std::string& h5) {
  return rsec::largestComponent(storedRoadmap(s, h5)).vertexCount();
}

// Whether rsec's own query answering finds the scenario's start/goal path in
// a roadmap file's largest component.
bool rsecAnswers(const rsec::Scenario& s, const std::string& h5) {
  const rsec::Roadmap g = rsec::largestComponent(storedRoadmap(s, h5));
  return rsec::RoadmapQuerier(s, g, rsec::SerialExecutor()).shortestPath({s.start, s.goal}).has_value();
}

// OMPL's PRM seeded with `archive`, the export of `h5`'s largest component,
// asked across that component (from its first vertex to the one farthest
// along the roadmap): it loads every vertex and edge and solves at once, by
// a path no longer than the roadmap's own. (The scenario's query would have
// PRM grow the roadmap, and how it grows depends on its threads' timing: it
// failed under ASan with 5,000 milestones allowed, and solves in Release at 149.)
template <class Sc>
void expectPrmSolvesAcross(const Sc& s, const std::string& h5, const std::string& archive) {
  const typename Sc::Roadmap g = rsec::largestComponent(storedRoadmap(s, h5)).compacted();
  rsec::BasicPathSearch<typename Sc::Roadmap> search(g);
  rsec::VertexId far = 0;
  double across = 0;
  for (rsec::VertexId v = 1; v < g.idBound(); ++v) {
    const rsec::PathEnd from{0, 0}, to{v, 0};
    const double d = search.length({&from, 1}, {&to, 1}, g.state(v)).value();
    if (d > across) far = v, across = d;
  }
  Loaded loaded;
  const auto length = prmSolvesWith(s, archive, g.state(0), g.state(far), loaded, kAtOnce);
  EXPECT_EQ(loaded.milestones, g.vertexCount());
  EXPECT_EQ(loaded.edges, 2 * g.edgeCount());
  ASSERT_TRUE(length.has_value()) << "from vertex 0 to " << far << " of " << g.vertexCount();
  EXPECT_LE(*length, across * (1 + 1e-9));
}

// On alpha the query is the puzzle itself: no roadmap of a few thousand
// uniform samples reaches its start (rsec's own evaluation says so too), and
// OMPL's PRM would have to grow one of ~10^5 milestones (about 30 s). Where
// our roadmap answers, the seeded PRM must solve the query at once.
TEST(OmplInterop, OmplPrmSeededWithOurSparseRoadmapSolvesTheBuiltInsItAnswers) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const rsec::test::TempDir dir;
  std::vector<std::string> answered;
  for (const char* name : {"easy", "cubicles", "bugtrap", "alpha"}) {
    const std::string h5 = dir.file(std::string(name) + ".h5"), sparse = dir.file(std::string(name) + "-sparse.h5"),
                      archive = dir.file(std::string(name) + ".ompl");
    ASSERT_EQ(runRsec("generate -q -s " + std::string(name) + " -n 2000 -o " + h5).code, 0);
    ASSERT_EQ(runRsec("sparsify -q " + h5 + " -o " + sparse + " --drift 0.04").code, 0);
    const auto r = runRsec("export " + sparse + " --ompl " + archive + " --largest-component");
    ASSERT_EQ(r.code, 0) << r.output;
    const rsec::Scenario s = rsec::loadScenario(name);
    Loaded loaded;
    if (rsecAnswers(s, sparse)) {
      answered.push_back(name);
      EXPECT_TRUE(prmSolvesWith(s, archive, s.start, s.goal, loaded, kAtOnce)) << name;
    } else {
      prmSolvesWith(s, archive, s.start, s.goal, loaded, 1);  // loads, and does not trip over ompl#1112
    }
    EXPECT_EQ(loaded.milestones, largestComponentSize(s, sparse)) << name;
  }
  EXPECT_EQ(answered, (std::vector<std::string>{"easy", "cubicles", "bugtrap"}));
}

// og::PRMstar's roadmap of the scenario, solving its query until it has
// `milestones` vertices, as PlannerDataStorage stores it; returns its PlannerData's edge count (directed).
template <class Sc>
unsigned storePrmStarArchive(const Sc& s, unsigned milestones, const std::string& archive, unsigned& vertices) {
  rsec::ompl_bridge::reseedOmpl(1);
  const auto si = rsec::ompl_bridge::omplSpaceFor(s);
  og::PRMstar planner(si);
  planner.setProblemDefinition(omplQuery<Sc>(si, s.start, s.goal));
  planner.setup();
  planner.solve(ob::PlannerTerminationCondition([&] { return planner.milestoneCount() >= milestones; }));
  ob::PlannerData data(si);
  planner.getPlannerData(data);
  ob::PlannerDataStorage().store(data, archive.c_str());
  vertices = data.numVertices();
  return data.numEdges();
}

// OMPL's PRMstar roadmap through `rsec import`, `roadmap check`, `sparsify`
// and `export`, and back into OMPL's PRM, which must solve a query across it.
template <class Sc>
void throughRsecAndBack(const Sc& s, const std::string& scenario, unsigned milestones, double drift) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const rsec::test::TempDir dir;
  const std::string archive = dir.file("prmstar.ompl");
  unsigned vertices = 0;
  const unsigned directed = storePrmStarArchive(s, milestones, archive, vertices);
  const std::string imported = dir.file("imported.h5"), sparse = dir.file("sparse.h5"), back = dir.file("back.ompl");
  auto r = runRsec("import --ompl " + archive + " -s " + scenario + " -o " + imported);
  ASSERT_EQ(r.code, 0) << r.output;
  // PRM's getPlannerData adds its edges without a cost (weight 1): every weight is recomputed.
  EXPECT_NE(r.output.find(std::to_string(directed / 2) + " differed"), std::string::npos) << r.output;
  const auto stored = storedRoadmap(s, imported);
  EXPECT_EQ(stored.vertexCount(), vertices);
  EXPECT_EQ(2 * stored.edgeCount(), directed);  // OMPL stores each edge both ways
  r = runRsec("roadmap check " + imported);
  EXPECT_EQ(r.code, 0) << r.output;  // OMPL's motions pass our local planner
  ASSERT_EQ(runRsec("sparsify -q " + imported + " -o " + sparse + " --drift " + std::to_string(drift)).code, 0);
  EXPECT_LT(storedRoadmap(s, sparse).vertexCount(), vertices / 2);
  ASSERT_EQ(runRsec("export " + sparse + " --ompl " + back + " --largest-component").code, 0);
  expectPrmSolvesAcross(s, sparse, back);
}

TEST(OmplInterop, PrmStarRoadmapThroughRsecAndBackIntoOmpl) {
  throughRsecAndBack(rsec::loadScenario("easy"), "easy", 1500, 0.04);
}

// The same in a robot's joint space: OMPL's RealVectorStateSpace of the Panda's limits.
TEST(OmplInterop, ARobotsPrmStarRoadmapThroughRsecAndBackIntoOmpl) {
  throughRsecAndBack(rsec::loadRobotScenario("panda_shelf"), "panda_shelf", 250, 0.32);
}

// An OMPL-built arm roadmap made ten times smaller, seeded so that it is the same roadmap each
// time: OMPL's PRMstar (grown and expanded by collision checks, core/ompl/
// ompl_prm_star.h) stored by OMPL's PlannerDataStorage, imported,
// sparsified at least 10x at no more than 102 % average path length,
// exported, and solved across by OMPL's PRM.
TEST(OmplInterop, AnOmplRoadmapOfTheArmSparsifiedTenfoldIsSolvedByOmplsPrm) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const rsec::test::TempDir dir;
  const rsec::RobotScenario s = rsec::loadRobotScenario("panda_shelf");
  const std::string built = dir.file("built.h5"), archive = dir.file("prmstar.ompl"), imported = dir.file("imp.h5"),
                    sparse = dir.file("sparse.h5"), back = dir.file("back.ompl"), report = dir.file("e.json");
  ASSERT_EQ(runRsec("generate -q -s panda_shelf --generator ompl -n 300 --seed 1 -o " + built).code, 0);
  ASSERT_EQ(runRsec("export " + built + " --ompl " + archive).code, 0);
  ASSERT_EQ(runRsec("import --ompl " + archive + " -s panda_shelf -o " + imported).code, 0);
  ASSERT_EQ(runRsec("sparsify -q " + imported + " -o " + sparse + " --drift 0.32").code, 0);
  auto r = runRsec("evaluate --original " + imported + " --sparse " + sparse + " --queries 60 --json " + report);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto comparison = nlohmann::json::parse(rsec::test::readText(report))["sparse"][0]["comparison"];
  std::printf("OMPL's PRMstar roadmap of the arm: compression %.2f at %.1f %% path length\n",
              comparison["compression"].get<double>(), 100 * comparison["path_degradation"].get<double>());
  EXPECT_GE(comparison["compression"].get<double>(), 10.0) << comparison;
  EXPECT_LE(comparison["path_degradation"].get<double>(), 1.02) << comparison;
  ASSERT_EQ(runRsec("export " + sparse + " --ompl " + back + " --largest-component").code, 0);
  expectPrmSolvesAcross(s, sparse, back);
}

// What rsec writes of a robot's roadmap is OMPL's: PlannerDataStorage loads
// the states into its RealVectorStateSpace as they were, GraphML gives them
// to 6 digits; an archive of other joints is refused by its signature.
TEST(OmplInterop, ARobotsRoadmapFilesAreOmplsRealVectorStates) {
  const rsec::test::TempDir dir;
  const rsec::RobotScenario s = rsec::loadRobotScenario("panda_shelf");
  const std::string h5 = dir.file("panda.h5"), archive = dir.file("panda.ompl"), graphml = dir.file("panda.graphml");
  ASSERT_EQ(runRsec("generate -q -s panda_shelf -n 60 -o " + h5).code, 0);
  ASSERT_EQ(runRsec("export " + h5 + " --ompl " + archive + " --graphml " + graphml).code, 0);
  const rsec::JointRoadmap g = storedRoadmap(s, h5);
  ob::PlannerData data(rsec::ompl_bridge::omplSpaceFor(s));
  ob::PlannerDataStorage().load(archive.c_str(), data);
  ASSERT_EQ(data.numVertices(), g.vertexCount());
  EXPECT_EQ(data.numEdges(), 2 * g.edgeCount());
  for (unsigned v = 0; v < data.numVertices(); ++v)
    EXPECT_EQ(rsec::ompl_bridge::fromOmpl(data.getVertex(v).getState(), s.space), g.state(v)) << v;
  const auto fromGraphML = rsec::importGraphML(graphml, s).roadmap;
  ASSERT_EQ(fromGraphML.vertexCount(), g.vertexCount());
  for (rsec::VertexId v = 0; v < g.idBound(); ++v)
    EXPECT_LT((fromGraphML.state(v) - g.state(v)).cwiseAbs().maxCoeff(), 1e-5 * s.diagonal()) << v;
  g.forEachEdge([&](rsec::VertexId u, rsec::VertexId v, double) { EXPECT_TRUE(fromGraphML.hasEdge(u, v)); });
  // The same robot without its last joint: OMPL's signature names 6 dimensions.
  auto joints = s.space.joints();
  joints.pop_back();
  rsec::RobotScenario six{s.name, s.source, s.hash, rsec::JointSpace(joints), nullptr, s.start, s.goal};
  EXPECT_NE(rsec::test::inputErrorOf([&] { rsec::importPlannerData(archive, six); }).find("not R6, the robot's 6 joints"),
            std::string::npos);
  EXPECT_NE(rsec::test::inputErrorOf([&] { rsec::importPlannerData(archive, rsec::loadScenario("easy")); }).find("not SE(3)"),
            std::string::npos);
  auto weighted = s.space.joints();
  weighted[2].weight = 2;
  rsec::RobotScenario heavy{s.name, s.source, s.hash, rsec::JointSpace(weighted), nullptr, s.start, s.goal};
  EXPECT_THROW(rsec::importPlannerData(archive, heavy), rsec::SettingsError);
}

TEST(OmplInterop, GraphMLRoundTripKeepsTheGraphAndTheStatesToSixDigits) {
  const rsec::test::TempDir dir;
  const rsec::Scenario s = rsec::loadScenario("easy");
  const std::string h5 = dir.file("easy.h5"), graphml = dir.file("easy.graphml"), back = dir.file("back.h5");
  ASSERT_EQ(runRsec("generate -q -s easy -n 200 -o " + h5).code, 0);
  ASSERT_EQ(runRsec("export " + h5 + " --graphml " + graphml).code, 0);
  const auto r = runRsec("import --graphml " + graphml + " -s easy -o " + back);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto a = rsec::loadRoadmap(h5).roadmap, b = rsec::loadRoadmap(back).roadmap;
  ASSERT_EQ(a.vertexCount(), b.vertexCount());
  ASSERT_EQ(a.edgeCount(), b.edgeCount());
  for (rsec::VertexId v = 0; v < a.idBound(); ++v) {
    EXPECT_LT((a.state(v).t - b.state(v).t).norm(), 1e-5 * s.diagonal()) << v;
    EXPECT_LT(a.state(v).q.angularDistance(b.state(v).q), 1e-4) << v;
  }
  a.forEachEdge([&](rsec::VertexId u, rsec::VertexId v, double) { EXPECT_TRUE(b.hasEdge(u, v)) << u << "-" << v; });
  const std::string text = rsec::test::readText(graphml), coords = "<data key=\"key0\">";  // node n0's, the first
  const std::size_t at = text.find(coords) + coords.size();
  dir.write("bad.graphml", text.substr(0, at) + "x" + text.substr(at));
  EXPECT_NE(rsec::test::inputErrorOf([&] { rsec::importGraphML(dir.file("bad.graphml"), s); }).find("node 0: coords"),
            std::string::npos);
  dir.write("bad2.graphml", "<graphml><graph><node id=");
  EXPECT_NE(rsec::test::inputErrorOf([&] { rsec::importGraphML(dir.file("bad2.graphml"), s); }).find("not GraphML"),
            std::string::npos);
}

TEST(OmplInterop, ImportRefusesWhatIsNotAnSe3PlannerDataArchive) {
  const rsec::test::TempDir dir;
  const rsec::Scenario s = rsec::loadScenario("easy");
  dir.write("text.ompl", "<graphml/>");
  dir.write("empty.ompl", "");
  EXPECT_NE(rsec::test::inputErrorOf([&] { rsec::importPlannerData(dir.file("text.ompl"), s); })
                .find("not a Boost binary archive"),
            std::string::npos);
  EXPECT_NE(rsec::test::inputErrorOf([&] { rsec::importPlannerData(dir.file("empty.ompl"), s); }).find("empty.ompl"),
            std::string::npos);
  EXPECT_NE(rsec::test::inputErrorOf([&] { rsec::importPlannerData(dir.file("missing.ompl"), s); }).find("file not found"),
            std::string::npos);
  // An SE(2) roadmap, as OMPL writes it.
  auto se2 = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds b(2);
  b.setLow(0), b.setHigh(1);
  se2->setBounds(b);
  auto si = std::make_shared<ob::SpaceInformation>(se2);
  si->setup();
  ob::PlannerData data(si);
  ob::ScopedState<> a(si);
  a.random();
  data.addVertex(ob::PlannerDataVertex(a.get()));
  ob::PlannerDataStorage().store(data, dir.file("se2.ompl").c_str());
  EXPECT_NE(rsec::test::inputErrorOf([&] { rsec::importPlannerData(dir.file("se2.ompl"), s); }).find("not SE(3)"),
            std::string::npos);
  // Cut short: the header promises more than follows.
  rsec::Roadmap g;
  for (int i = 0; i < 50; ++i) g.addVertex(s.start);
  rsec::exportPlannerData(dir.file("good.ompl"), g, s);
  const std::string good = rsec::test::readText(dir.file("good.ompl"));
  for (std::size_t cut : {good.size() / 2, good.size() - 3}) {
    dir.write("cut.ompl", good.substr(0, cut));
    EXPECT_NE(rsec::test::inputErrorOf([&] { rsec::importPlannerData(dir.file("cut.ompl"), s); }).find("cut.ompl"),
              std::string::npos)
        << cut;
  }
}

}  // namespace
