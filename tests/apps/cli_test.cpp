// The rsec command line end to end: outputs, summaries and exit codes.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "command.h"
#include "files.h"
#include "roadmaps.h"
#include "rsec/io/roadmap_h5.h"
#include "worlds.h"

namespace {

using Result = rsec::test::CommandResult;
Result rsec(const std::string& args) { return ::rsec::test::runRsec(args); }

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

class Cli : public ::testing::Test {
 protected:
  rsec::test::TempDir dir;
};

TEST_F(Cli, HelpExplainsEveryCommand) {
  const Result r = rsec("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* cmd : {"scenario", "generate", "sparsify", "repair", "roadmap", "--threads"}) EXPECT_TRUE(contains(r.output, cmd)) << cmd;
  EXPECT_TRUE(contains(rsec("sparsify --help").output, "--drift"));
  EXPECT_EQ(rsec("").code, 2);
  EXPECT_EQ(rsec("frobnicate").code, 2);
}

TEST_F(Cli, ScenarioInfoReportsTheBuiltins) {
  const Result r = rsec("scenario info bugtrap");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "start         (0, 0, 0) valid"));
  EXPECT_TRUE(contains(r.output, "checks/s"));
  const Result missing = rsec("scenario info " + dir.file("nope.cfg"));
  EXPECT_EQ(missing.code, 2);
  EXPECT_TRUE(contains(missing.output, "nope.cfg: file not found")) << missing.output;
}

TEST_F(Cli, ScenarioInfoReportsARobotScenario) {
  const Result r = rsec("scenario info panda_shelf");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "robot panda")) << r.output;
  EXPECT_TRUE(contains(r.output, "panda_joint4 [-3.0718, -0.0698]")) << r.output;
  EXPECT_TRUE(contains(r.output, "13 link pairs checked")) << r.output;
  EXPECT_TRUE(contains(r.output, "start         0 -0.785 0 -2.356 0 1.571 0.785 valid")) << r.output;
  EXPECT_TRUE(contains(r.output, "certificates  off under auto")) << r.output;
  // The arm's base sits on the table: reaching down through it is refused, naming the key.
  const std::string cfg = dir.file("down.cfg");
  dir.write("down.cfg", "[problem]\nurdf=" + std::string(RSEC_DATA_DIR) + "/robots/panda/panda.urdf\nworld=" +
                            std::string(RSEC_DATA_DIR) + "/scenarios/panda_shelf_env.obj\n"
                            "start=0 1.7 0 -0.1 0 1.5 0\ngoal=0 -0.785 0 -2.356 0 1.571 0.785\n");
  const Result down = rsec("scenario info " + cfg);
  EXPECT_EQ(down.code, 2) << down.output;
  EXPECT_TRUE(contains(down.output, "INVALID (panda_hand - world)")) << down.output;
  EXPECT_TRUE(contains(down.output, "down.cfg: start: start is invalid: panda_hand - world")) << down.output;
}

TEST_F(Cli, ARobotsRoadmapIsGeneratedSparsifiedAndEvaluatedInItsJointSpace) {
  const std::string prm = dir.file("p.h5"), rsec_out = dir.file("p-rsec.h5"), spanner = dir.file("p-spanner.h5");
  const Result generate = rsec("generate -s panda_shelf -n 60 -q -o " + prm);
  ASSERT_EQ(generate.code, 0) << generate.output;
  EXPECT_TRUE(contains(generate.output, "generated panda_shelf: 60 vertices")) << generate.output;
  const Result contract = rsec("sparsify " + prm + " -o " + rsec_out + " --drift 0.16 -q");
  ASSERT_EQ(contract.code, 0) << contract.output;
  EXPECT_TRUE(contains(contract.output, "with rsec (drift 0.16")) << contract.output;
  ASSERT_EQ(rsec("sparsify " + prm + " -o " + spanner + " -m spanner --spanner-k 3 -q").code, 0);
  for (const std::string method : {"relaxed --drift 0.16", "greedy_spanner --greedy-stretch 2"}) {  // the other joint-space methods
    const std::string out = dir.file("p-" + method.substr(0, method.find(' ')) + ".h5");
    ASSERT_EQ(rsec("sparsify " + prm + " -o " + out + " -m " + method + " -q").code, 0) << method;
    EXPECT_EQ(rsec("roadmap check " + out).code, 0) << method;
  }
  const Result hybrid = rsec("sparsify " + prm + " -o " + dir.file("h.h5") + " -m hybrid -q");
  EXPECT_EQ(hybrid.code, 2);
  EXPECT_TRUE(contains(hybrid.output, "method: hybrid takes a rigid body's roadmap so far")) << hybrid.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("h.h5")));
  const Result evaluate = rsec("evaluate --original " + prm + " --sparse " + rsec_out + " --sparse " + spanner +
                               " --queries 10 --connectivity 10 --json " + dir.file("e.json"));
  ASSERT_EQ(evaluate.code, 0) << evaluate.output;
  const auto report = nlohmann::json::parse(rsec::test::readText(dir.file("e.json")));
  ASSERT_EQ(report["sparse"].size(), 2u);
  EXPECT_GT(report["sparse"][0]["comparison"]["compression"].get<double>(), 1.0);
  EXPECT_EQ(report["scenario"], "panda_shelf");
  const Result simplified =
      rsec("evaluate --original " + prm + " --sparse " + rsec_out + " --simplify --queries 10 --connectivity 10");
  EXPECT_EQ(simplified.code, 0) << simplified.output;  // OMPL's PathSimplifier in the RealVectorStateSpace
  EXPECT_TRUE(contains(simplified.output, "simplified")) << simplified.output;
  const Result info = rsec("roadmap info " + rsec_out);
  ASSERT_EQ(info.code, 0) << info.output;
  EXPECT_TRUE(contains(info.output, "state space  R7 (panda_joint1 panda_joint2")) << info.output;
  EXPECT_TRUE(contains(info.output, "compression  ")) << info.output;
  const Result check = rsec("roadmap check " + rsec_out);  // the drift bound too, in the joint space's diagonal
  EXPECT_EQ(check.code, 0) << check.output;
  const Result ompl = rsec("generate -s panda_shelf -n 60 -q --generator ompl -o " + dir.file("o.h5"));
  ASSERT_EQ(ompl.code, 0) << ompl.output;
  EXPECT_TRUE(contains(ompl.output, "OMPL's og::PRMstar")) << ompl.output;
  EXPECT_EQ(rsec("roadmap check " + dir.file("o.h5")).code, 0);
  // Queries in joint space: the start and a pose of the hand turned a little, which joins it directly.
  dir.write("q.txt", "0 -0.785 0 -2.356 0 1.571 0.785   0 -0.785 0 -2.356 0 1.571 0.9\n");
  const Result plan = rsec("plan " + rsec_out + " --query-file " + dir.file("q.txt") + " --json " + dir.file("p.json"));
  ASSERT_EQ(plan.code, 0) << plan.output;
  const auto planned = nlohmann::json::parse(rsec::test::readText(dir.file("p.json")));
  EXPECT_EQ(planned["queries"][0]["states"][0].size(), 7u);
  EXPECT_NEAR(planned["queries"][0]["length"].get<double>(), 0.115, 1e-12);
  const Result short_start = rsec("plan " + rsec_out + " --start 0,0,0");
  EXPECT_EQ(short_start.code, 2);
  EXPECT_TRUE(contains(short_start.output, "--start: 3 numbers, expected 7 (the 7 joint values)")) << short_start.output;
  const Result view = rsec("view " + prm + " " + rsec_out + " -s panda_shelf -o " + dir.file("v.html"));
  EXPECT_EQ(view.code, 0) << view.output;
  EXPECT_TRUE(contains(view.output, "view of panda_shelf: 2 roadmaps")) << view.output;
  // The global repair after the contraction, as sparsify --repair-stretch gives it.
  const Result repaired = rsec("repair " + prm + " " + rsec_out + " -t 1.2 -q -o " + dir.file("p-repaired.h5"));
  ASSERT_EQ(repaired.code, 0) << repaired.output;
  ASSERT_EQ(rsec("sparsify " + prm + " -o " + dir.file("p-both.h5") + " --drift 0.16 --repair-stretch 1.2 -q").code, 0);
  EXPECT_EQ(rsec::test::readText(dir.file("p-repaired.h5")).size(), rsec::test::readText(dir.file("p-both.h5")).size());
  EXPECT_EQ(rsec("roadmap check " + dir.file("p-repaired.h5")).code, 0);
  // The batch runs the methods of joint space on it, and refuses the others by name.
  const Result batch = rsec("batch --scenarios panda_shelf --methods rsec,hybrid --setting quick --dry-run --out " +
                            dir.file("b"));
  EXPECT_EQ(batch.code, 2);
  EXPECT_TRUE(contains(batch.output, "--methods hybrid: takes a rigid body's roadmap so far, and panda_shelf is a "
                                     "robot's scenario")) << batch.output;
}

TEST_F(Cli, GenerateSparsifyCheckPipeline) {
  const std::string prm = dir.file("easy.h5"), sparse = dir.file("easy-rsec.h5");
  const Result g = rsec("generate -s easy -n 300 --seed 3 -q -o " + prm);
  ASSERT_EQ(g.code, 0) << g.output;
  EXPECT_TRUE(contains(g.output, "generated easy: 300 vertices"));
  const Result s = rsec("sparsify " + prm + " -o " + sparse + " --drift 0.2 -q --threads 2");
  ASSERT_EQ(s.code, 0) << s.output;
  EXPECT_TRUE(contains(s.output, "|V| 300 -> "));
  EXPECT_TRUE(contains(s.output, "compression"));
  const Result c = rsec("roadmap check " + sparse);
  EXPECT_EQ(c.code, 0) << c.output;
  EXPECT_TRUE(contains(c.output, "ok ")) << c.output;
}

// The hybrid's output promises RSEC's drift bound, which `roadmap check`
// verifies; `roadmap info` gives its compression against the input.
TEST_F(Cli, HybridAndOmplConnectedRoadmaps) {
  const std::string prm = dir.file("easy.h5"), sparse = dir.file("easy-hybrid.h5");
  const Result g = rsec("generate -s easy -n 300 --connect ompl -q -o " + prm);
  ASSERT_EQ(g.code, 0) << g.output;
  const Result s = rsec("sparsify " + prm + " -o " + sparse + " --method hybrid --hybrid-k 3 --drift 0.1 -q");
  ASSERT_EQ(s.code, 0) << s.output;
  EXPECT_TRUE(contains(s.output, "with hybrid (drift 0.1, ")) << s.output;
  EXPECT_TRUE(contains(s.output, ", spanner_k 3)")) << s.output;
  const Result k = rsec("sparsify " + prm + " -o " + sparse + " --method hybrid --spanner-k 3 -q");  // the spanner's option
  EXPECT_EQ(k.code, 2) << k.output;
  EXPECT_TRUE(contains(k.output, "rsec: error: --spanner-k: taken by spanner, not by the hybrid method")) << k.output;
  EXPECT_TRUE(contains(s.output, "spanner stage: |E| ")) << s.output;
  const Result c = rsec("roadmap check " + sparse);
  EXPECT_EQ(c.code, 0) << c.output;
  EXPECT_TRUE(contains(c.output, "generator hybrid, 0 problems")) << c.output;
  const Result i = rsec("roadmap info " + prm);
  EXPECT_TRUE(contains(i.output, "\"connect\":\"ompl\"")) << i.output;
  EXPECT_TRUE(contains(rsec("roadmap info " + sparse).output, "against its input"));
}

// Relaxed and stretch-guarded outputs pass `roadmap check` (drift included).
TEST_F(Cli, RelaxedAndGuardedRoadmapsPassTheCheck) {
  const std::string prm = dir.file("cubicles.h5");
  ASSERT_EQ(rsec("generate -s cubicles -n 400 -q -o " + prm).code, 0);
  for (const std::string method : {"--method relaxed --relax 3 --relax-stretch 2", "--max-stretch 1.3",
                                    "--method relaxed --max-stretch 1.3"}) {
    const std::string out = dir.file("sparse.h5");
    const Result s = rsec("sparsify " + prm + " -o " + out + " --drift 0.1 -q " + method);
    ASSERT_EQ(s.code, 0) << method << "\n" << s.output;
    const Result c = rsec("roadmap check " + out);
    EXPECT_EQ(c.code, 0) << method << "\n" << c.output;
    EXPECT_TRUE(contains(c.output, " 0 problems")) << c.output;
    EXPECT_TRUE(contains(rsec("roadmap info " + out).output, method.starts_with("--max") ? "\"max_stretch\":1.3" : "\"relax\":"))
        << method;
    std::filesystem::remove(out);
  }
}

// `rsec repair` on a contraction gives what `sparsify --repair-stretch` gives
// (every dataset and the recorded parameters), and refuses what it cannot
// repair, writing nothing.
TEST_F(Cli, RepairAloneEqualsTheRepairAfterContracting) {
  const std::string prm = dir.file("easy.h5"), sparse = dir.file("s.h5"), both = dir.file("sr.h5"), out = dir.file("r.h5");
  ASSERT_EQ(rsec("generate -s easy -n 600 --seed 3 -q -o " + prm).code, 0);
  ASSERT_EQ(rsec("sparsify " + prm + " -o " + sparse + " --drift 0.16 --seed 2 -q").code, 0);
  const Result s = rsec("sparsify " + prm + " -o " + both + " --drift 0.16 --seed 2 --repair-stretch 1.1 -q");
  ASSERT_EQ(s.code, 0) << s.output;
  ASSERT_TRUE(contains(s.output, "repair: pairs ")) << s.output;
  EXPECT_FALSE(contains(s.output, ", violations 0,")) << "the bound must have something to repair";
  const Result r = rsec("repair " + prm + " " + sparse + " -o " + out + " --repair-stretch 1.1 -q");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "repaired " + sparse + " to stretch 1.1")) << r.output;
  const auto a = ::rsec::loadRoadmap(both), b = ::rsec::loadRoadmap(out);
  ::rsec::test::expectIdentical(a.roadmap, b.roadmap);
  EXPECT_EQ(a.info.parameters, b.info.parameters);
  EXPECT_EQ(a.info.generator, b.info.generator);
  for (const auto& [args, says] : std::vector<std::pair<std::string, std::string>>{
           {prm + " " + out, "repair_stretch: already repaired"},
           {sparse + " " + sparse, "made from a roadmap of another size"},
           {prm + " " + prm, "attribute generator: is prm_star"},
           {prm + " " + sparse + " --repair-stretch 0.9", "repair_stretch: must be a number >= 1"}}) {
    const std::string refused = dir.file("refused.h5");
    const Result bad = rsec("repair " + args + " -o " + refused + " -q");
    EXPECT_EQ(bad.code, 2) << args << "\n" << bad.output;
    EXPECT_TRUE(contains(bad.output, says)) << bad.output;
    EXPECT_FALSE(std::filesystem::exists(refused));
  }
}

TEST_F(Cli, EvaluateComparesAndRefusesAnotherScenario) {
  const std::string easy = dir.file("easy.h5"), sparse = dir.file("sparse.h5"), other = dir.file("bug.h5");
  ASSERT_EQ(rsec("generate -s easy -n 200 -q -o " + easy).code, 0);
  ASSERT_EQ(rsec("sparsify " + easy + " -o " + sparse + " --method spanner --spanner-k 3").code, 0);
  ASSERT_EQ(rsec("generate -s bugtrap -n 100 -q -o " + other).code, 0);
  const Result r = rsec("evaluate --original " + easy + " --sparse " + sparse + " --queries 10 --connectivity 20 --json " +
                        dir.file("e.json"));
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "degradation"));
  const auto report = nlohmann::json::parse(rsec::test::readText(dir.file("e.json")));
  for (const auto& q : report["sparse"][0]["comparison"]["queries"]) EXPECT_TRUE(q.contains("joined_alike")) << q;
  const Result refused = rsec("evaluate --original " + easy + " --sparse " + other + " --json " + dir.file("f.json"));
  EXPECT_EQ(refused.code, 2);
  EXPECT_TRUE(contains(refused.output, "refusing to compare")) << refused.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("f.json")));
}

// --simplify: OMPL's simplifier on both roadmaps' paths of each query; it
// only shortens them, and the raw comparison stays as it was.
TEST_F(Cli, EvaluateSimplifiedComparesThePathsAUserRuns) {
  const std::string easy = dir.file("easy.h5"), sparse = dir.file("sparse.h5");
  ASSERT_EQ(rsec("generate -s easy -n 300 -q -o " + easy).code, 0);
  ASSERT_EQ(rsec("sparsify " + easy + " -o " + sparse + " -d 0.1 -q").code, 0);
  const std::string common = "evaluate --original " + easy + " --sparse " + sparse + " --queries 12 --connectivity 20 ";
  ASSERT_EQ(rsec(common + "--json " + dir.file("raw.json")).code, 0);
  const Result r = rsec(common + "--simplify --json " + dir.file("simple.json"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, sparse + " simplified")) << r.output;
  const auto raw = nlohmann::json::parse(rsec::test::readText(dir.file("raw.json")))["sparse"][0];
  const auto simple = nlohmann::json::parse(rsec::test::readText(dir.file("simple.json")))["sparse"][0];
  EXPECT_EQ(raw["comparison"], simple["comparison"]);
  const auto& queries = simple["simplified_comparison"]["queries"];
  ASSERT_EQ(queries.size(), raw["comparison"]["queries"].size());
  ASSERT_GT(queries.size(), 0u);
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const auto& before = raw["comparison"]["queries"][i];
    EXPECT_EQ(queries[i]["query"], before["query"]);
    EXPECT_FALSE(queries[i].contains("joined_alike")) << "of raw paths only";
    EXPECT_LE(queries[i]["sparse"].get<double>(), before["sparse"].get<double>() + 1e-9);
    EXPECT_LE(queries[i]["original"].get<double>(), before["original"].get<double>() + 1e-9);
  }
}

TEST_F(Cli, NonsenseParametersExitTwoAndWriteNothing) {
  const std::string prm = dir.file("easy.h5"), out = dir.file("out.h5");
  ASSERT_EQ(rsec("generate -s easy -n 100 -q -o " + prm).code, 0);
  for (const std::string& args : {"sparsify " + prm + " -o " + out + " --drift -1",
                                  "sparsify " + prm + " -o " + out + " --heuristic best",
                                  "sparsify " + prm + " -o " + out + " --scenario cubicles",
                                  "sparsify " + prm + " -o " + out + " --seed abc",
                                  "sparsify " + prm + " -o " + out + " --seed 99999999999999999999",
                                  "sparsify " + prm + " -o " + out + " --certificates maybe",
                                  "sparsify " + prm + " -o " + out + " --method spars2 --spars2-stretch 1",
                                  "sparsify " + prm + " -o " + out + " --method spars2 --sparse-delta 2",
                                  "sparsify " + prm + " -o " + out + " --method hybrid --hybrid-k 0",
                                  "sparsify " + prm + " -o " + out + " --relax 2",
                                  "sparsify " + prm + " -o " + out + " --method relaxed --relax-stretch 0.5",
                                  "sparsify " + prm + " -o " + out + " --method spanner --max-stretch 1.5",
                                  "sparsify " + prm + " -o " + out + " --max-stretch 0.9",
                                  "generate -s easy --connect ompl --k 5 -o " + out,
                                  "generate -s easy --seed -1 -o " + out, "generate -s easy -n 1 -o " + out,
                                  "generate -s easy --setting huge -o " + out,
                                  "generate -s easy --expansion-checks 100 -o " + out,
                                  "generate -s easy --generator ompl --growth-checks 0 -o " + out,
                                  "batch --scenarios easy --quick --expansion-checks 100 --out " + dir.file("b"),
                                  "batch --scenarios easy --quick --generator ompl --expansion-checks 0 --out " +
                                      dir.file("b")}) {
    const Result r = rsec(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
  }
  EXPECT_TRUE(contains(rsec("sparsify " + prm + " -o " + out + " --scenario cubicles").output, "scenario_hash"));
}

TEST_F(Cli, CorruptRoadmapIsAClearError) {
  dir.write("bad.h5", "garbage");
  const Result r = rsec("sparsify " + dir.file("bad.h5") + " -o " + dir.file("out.h5"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.output, "bad.h5: not an HDF5 file")) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.h5")));
}

// rsec view names the three.js file it cannot read, and writes no page.
TEST_F(Cli, ViewWithoutThreeJsIsAClearError) {
  const std::string prm = dir.file("easy.h5"), page = dir.file("view.html");
  ASSERT_EQ(rsec("generate -s easy -n 50 -q -o " + prm).code, 0);
  const Result missing = rsec("view -s easy " + prm + " --three-js " + dir.file("none.js") + " -o " + page);
  EXPECT_EQ(missing.code, 2);
  EXPECT_TRUE(contains(missing.output, "none.js: three.js not found")) << missing.output;
  std::filesystem::create_directory(dir.file("js"));
  const Result directory = rsec("view -s easy " + prm + " --three-js " + dir.file("js") + " -o " + page);
  EXPECT_EQ(directory.code, 2);
  EXPECT_TRUE(contains(directory.output, "not a regular file")) << directory.output;
  EXPECT_FALSE(std::filesystem::exists(page));
}

TEST_F(Cli, OutputsNeverReplaceInputsDirectoriesOrDevices) {
  const std::string prm = dir.file("easy.h5");
  ASSERT_EQ(rsec("generate -s easy -n 100 -q -o " + prm).code, 0);
  const std::string before = rsec::test::readText(prm);
  std::filesystem::create_directory(dir.file("sub"));
  const std::vector<std::pair<std::string, std::string>> cases{
      {"sparsify " + prm + " -o " + prm, "is also an input of this command"},
      {"evaluate --original " + prm + " --queries 2 --connectivity 2 --json " + prm, "is also an input of this command"},
      {"sparsify " + prm + " -o " + dir.file("sub"), "exists and is not a regular file"},
      {"sparsify " + prm + " -o " + dir.file("sub") + "/", "an output must be a file name"},
      {"sparsify " + prm + " -o " + dir.file("none/x.h5"), "does not exist"},
      {"generate -s easy -n 100 -o /dev/null", "exists and is not a regular file"}};
  for (const auto& [args, expected] : cases) {
    const Result r = rsec(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, expected)) << args << "\n" << r.output;
  }
  EXPECT_EQ(rsec::test::readText(prm), before);
  EXPECT_TRUE(std::filesystem::is_directory(dir.file("sub")));
}

TEST_F(Cli, ASpannerKBeyondHalfTheVerticesIsClamped) {
  const std::string prm = dir.file("easy.h5"), out = dir.file("sp.h5");
  ASSERT_EQ(rsec("generate -s easy -n 100 -q -o " + prm).code, 0);
  const Result r = rsec("sparsify " + prm + " -o " + out + " --method spanner --spanner-k 100000");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "k 100000 is clamped to 50")) << r.output;
}

// evaluate --protocol: the JSON names it and holds every protocol's figures.
TEST_F(Cli, EvaluateCountsQueriesUnderTheProtocolItNames) {
  const std::string prm = dir.file("e.h5"), sparse = dir.file("s.h5"), json = dir.file("v.json");
  ASSERT_EQ(rsec("generate -q -s easy -n 300 -o " + prm).code, 0);
  ASSERT_EQ(rsec("sparsify -q " + prm + " -o " + sparse + " --drift 0.1").code, 0);
  const Result r = rsec("evaluate --original " + prm + " --sparse " + sparse + " --protocol vertices --queries 30 --json " + json);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "path lengths under the vertices protocol")) << r.output;
  const auto report = nlohmann::json::parse(rsec::test::readText(json));
  EXPECT_EQ(report["protocol"], "vertices");
  const auto& entry = report["sparse"][0];
  EXPECT_EQ(entry["comparison"]["path_degradation"], entry["by_protocol"]["vertices"]["path_degradation"]);
  EXPECT_NE(entry["by_protocol"]["joined"]["path_degradation"], entry["by_protocol"]["vertices"]["path_degradation"]);
  EXPECT_EQ(rsec("evaluate --original " + prm + " --protocol random").code, 2);
}

}  // namespace
