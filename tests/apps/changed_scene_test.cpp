// Roadmaps that outlive their scene, end to end: rsec revalidate records
// what a changed scene took and leaves an unchanged one's roadmap as it is;
// rsec plan --lazy on the roadmap answers as rsec plan on the revalidated
// one; a robot's roadmap made without a scene serves a problem set's cells
// (rsec bench --roadmap). Bad input writes nothing and exits 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "command.h"
#include "files.h"
#include "moveit_cell.h"
#include "rsec/io/roadmap_h5.h"

namespace rsec {
namespace {

namespace fs = std::filesystem;
using test::runRsec;

const std::string kScenarios = std::string(RSEC_DATA_DIR) + "/scenarios/";

class ChangedSceneCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    // Cubicles with a box in the middle, as an OMPL.app .cfg of its own.
    std::ofstream(dir_->file("box_env.obj")) << test::readText(kScenarios + "cubicles_env.obj") << boxObj(448);
    std::string cfg = test::readText(kScenarios + "cubicles.cfg");
    cfg.replace(cfg.find("robot=cubicles_robot.obj"), 24, "robot=" + kScenarios + "cubicles_robot.obj");
    cfg.replace(cfg.find("world=cubicles_env.obj"), 22, "world=box_env.obj");
    dir_->write("box.cfg", cfg);
    ASSERT_EQ(runRsec("generate -s cubicles -n 600 -q -o " + file("g.h5")).code, 0);
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string file(const std::string& name) { return dir_->file(name); }
  // An OBJ box over [-40, 40] x [-40, 40] x [-60, 60], after `before` vertices.
  static std::string boxObj(int before) {
    std::ostringstream s;
    for (int i = 0; i < 8; ++i) s << "v " << (i & 4 ? 40 : -40) << ' ' << (i & 2 ? 40 : -40) << ' ' << (i & 1 ? 60 : -60) << '\n';
    for (const auto& f : {"1 2 4", "1 4 3", "5 7 8", "5 8 6", "1 5 6", "1 6 2", "3 4 8", "3 8 7", "1 3 7", "1 7 5",
                          "2 6 8", "2 8 4"}) {
      std::istringstream in(f);
      s << 'f';
      for (int v; in >> v;) s << ' ' << v + before;
      s << '\n';
    }
    return s.str();
  }
  static inline test::TempDir* dir_ = nullptr;
};

TEST_F(ChangedSceneCli, RevalidateRecordsWhatTheSceneTook) {
  const auto r = runRsec("revalidate " + file("g.h5") + " -s " + file("box.cfg") + " -o " + file("r.h5") + " --json " +
                         file("r.json"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("revalidated"), std::string::npos) << r.output;
  const auto stored = loadRoadmap(file("r.h5"));
  EXPECT_EQ(stored.info.generator, "revalidate");
  EXPECT_NE(stored.info.scenario.find("box.cfg"), std::string::npos);
  const auto params = nlohmann::json::parse(stored.info.parameters);
  const auto& lost = params["revalidation"];
  EXPECT_GT(lost["lost_vertices"].get<int>() + lost["blocked_edges"].get<int>(), 0) << params;
  EXPECT_EQ(stored.roadmap.vertexCount(), lost["vertices"].get<std::size_t>() - lost["lost_vertices"].get<std::size_t>());
  EXPECT_EQ(params["query_k"], params["query_k"].get<unsigned>());
  EXPECT_EQ(nlohmann::json::parse(test::readText(file("r.json")))["revalidation"], lost);
  const auto info = runRsec("roadmap info " + file("r.h5"));
  EXPECT_NE(info.output.find("revalidated  in " + file("box.cfg") + ", from "), std::string::npos) << info.output;
  // An unchanged scene: the same roadmap.
  ASSERT_EQ(runRsec("revalidate " + file("g.h5") + " -s cubicles -o " + file("same.h5")).code, 0);
  const auto a = loadRoadmap(file("g.h5")).roadmap, b = loadRoadmap(file("same.h5")).roadmap;
  EXPECT_EQ(a.vertexCount(), b.vertexCount());
  EXPECT_EQ(a.edgeCount(), b.edgeCount());
}

TEST_F(ChangedSceneCli, LazyPlanningAnswersAsTheRevalidatedRoadmap) {
  ASSERT_EQ(runRsec("revalidate " + file("g.h5") + " -s " + file("box.cfg") + " -o " + file("r2.h5")).code, 0);
  // Queries across the box, from one corner of the cubicles to the other.
  dir_->write("q.txt", "-200 -150 50 0 0 0 1 200 150 -60 0 0 0 1\n-200 150 -60 0 0 0 1 200 -150 50 0 0 0 1\n"
                       "-100 0 0 0 0 0 1 100 0 0 0 0 0 1\n");
  const auto lazy = runRsec("plan " + file("g.h5") + " --lazy -s " + file("box.cfg") + " --query-file " + file("q.txt") +
                            " --json " + file("lazy.json"));
  const auto eager = runRsec("plan " + file("r2.h5") + " --query-file " + file("q.txt") + " --json " + file("eager.json"));
  EXPECT_NE(lazy.output.find("checked lazily in"), std::string::npos) << lazy.output;
  EXPECT_EQ(lazy.code, eager.code) << lazy.output << eager.output;
  const auto a = nlohmann::json::parse(test::readText(file("lazy.json"))), b = nlohmann::json::parse(test::readText(file("eager.json")));
  EXPECT_EQ(a["k"], b["k"]);
  ASSERT_EQ(a["queries"].size(), 3u);
  std::size_t answered = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(a["queries"][i].value("states", nlohmann::json()), b["queries"][i].value("states", nlohmann::json())) << i;
    answered += a["queries"][i]["answered"].get<bool>();
    EXPECT_TRUE(a["queries"][i].contains("collision_checks"));
  }
  EXPECT_GE(answered, 2u);
  EXPECT_GT(a["lazy_checks"]["vertices_checked"].get<int>(), 0);
}

TEST_F(ChangedSceneCli, BadInputExitsTwoAndWritesNothing) {
  // A rigid body's roadmap in a robot's scene, --scene without --lazy, an unknown fallback.
  dir_->write("robot.cfg", "[problem]\nurdf=" + std::string(RSEC_DATA_DIR) + "/robots/panda/panda.urdf\n");
  const auto kind = runRsec("revalidate " + file("g.h5") + " -s " + file("robot.cfg") + " -o " + file("no.h5"));
  EXPECT_EQ(kind.code, 2) << kind.output;
  EXPECT_NE(kind.output.find("robot's scenario"), std::string::npos) << kind.output;
  EXPECT_EQ(runRsec("plan " + file("g.h5") + " --scene x.yaml").code, 2);
  EXPECT_EQ(runRsec("plan " + file("g.h5") + " --lazy --fallback prm").code, 2);
  EXPECT_EQ(runRsec("revalidate " + file("g.h5") + " -s " + file("box.cfg") + " -o " + file("g.h5")).code, 2);
  EXPECT_FALSE(fs::exists(file("no.h5")));
}

// The Panda's arm as MoveIt's SRDF gives it: the collision pairs never
// checked, and the group of its seven joints.
std::string armSrdf() {
  std::string srdf = test::readText(std::string(RSEC_DATA_DIR) + "/robots/panda/panda.srdf");
  srdf.insert(srdf.rfind("</robot>"), "<group name=\"panda_arm\"><chain base_link=\"panda_link0\" tip_link=\"panda_link8\"/></group>\n");
  return srdf;
}

// The test cell's request with a goal for all seven joints.
std::string armRequest() {
  std::string r = test::kRequest;
  r.replace(r.find("position: -3.08"), 15, "position: -2.0");
  const std::string last = "      - {joint_name: panda_joint5, position: 0.1}\n";
  r.insert(r.find(last) + last.size(), "      - {joint_name: panda_joint6, position: 1.5}\n"
                                       "      - {joint_name: panda_joint7, position: 0.3}\n");
  return r;
}

TEST(RobotRoadmap, MadeWithoutASceneServesEachProblemsCell) {
  test::TempDir dir;
  dir.write("panda.srdf", armSrdf());
  dir.write("robot.cfg", "[problem]\nurdf=" + std::string(RSEC_DATA_DIR) + "/robots/panda/panda.urdf\nsrdf=panda.srdf\n");
  fs::create_directories(dir.file("set/box"));
  for (const char* n : {"0001", "0002"}) {
    dir.write(std::string("set/box/scene") + n + ".yaml", test::kScene);
    dir.write(std::string("set/box/request") + n + ".yaml", armRequest());
  }
  const auto info = runRsec("scenario info " + dir.file("robot.cfg"));
  EXPECT_NE(info.output.find("a robot without a query"), std::string::npos) << info.output;
  ASSERT_EQ(runRsec("generate -s " + dir.file("robot.cfg") + " -n 300 -q -o " + dir.file("arm.h5")).code, 0);
  const auto noQuery = runRsec("plan " + dir.file("arm.h5"));
  EXPECT_EQ(noQuery.code, 2);
  EXPECT_NE(noQuery.output.find("no start and goal of its own"), std::string::npos) << noQuery.output;

  const auto bench = runRsec("bench " + dir.file("set") + " --robot " + dir.file("robot.cfg") + " --roadmap " +
                             dir.file("arm.h5") + " -o " + dir.file("out") + " --time-limit 5 -q");
  ASSERT_EQ(bench.code, 0) << bench.output;
  EXPECT_NE(bench.output.find("| box | rrtconnect | 2 | 2 | 2 | 2 | 2 |"), std::string::npos) << bench.output;
  EXPECT_NE(bench.output.find("| box | lazy arm.h5 | 2 | 2 | 2 | 2 | 2 |"), std::string::npos) << bench.output;
  const auto j = nlohmann::json::parse(test::readText(dir.file("out/problems/box-0001.json")));
  EXPECT_TRUE(j["routes"]["lazy arm.h5"]["solved"].get<bool>()) << j;

  // The same cell by plan: the request's ends, lazily in the scene given beside the robot.
  const auto plan = runRsec("plan " + dir.file("arm.h5") + " --lazy -s " + dir.file("robot.cfg") + " --scene " +
                            dir.file("set/box/scene0001.yaml") + " --request " + dir.file("set/box/request0001.yaml"));
  EXPECT_EQ(plan.code, 0) << plan.output;
}

}  // namespace
}  // namespace rsec
