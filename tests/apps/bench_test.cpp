// rsec bench on a small problem set of two classes, MotionBenchMaker's
// layout: every problem loads into the Panda's cell and is solved, a JSON
// each and a row per class; a broken problem is reported and exits 1.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "command.h"
#include "files.h"
#include "moveit_cell.h"

namespace {

namespace fs = std::filesystem;
using rsec::test::runRsec;

class Bench : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* set : {"box", "shelf"}) {
      fs::create_directories(dir.file(std::string("set/") + set));
      for (const char* n : {"0001", "0002"}) {
        dir.write(std::string("set/") + set + "/scene" + n + ".yaml", rsec::test::kScene);
        dir.write(std::string("set/") + set + "/request" + n + ".yaml", goalNear(rsec::test::kRequest));
      }
    }
    dir.write("panda.srdf", rsec::test::kSrdf);
    dir.write("robot.cfg", "[problem]\nurdf=" + std::string(RSEC_DATA_DIR) + "/robots/panda/panda.urdf\nsrdf=panda.srdf\n");
  }
  // The cell's goal, moved off the base (its joint 4 within the limits).
  static std::string goalNear(std::string request) {
    const std::string from = "position: -3.08", to = "position: -2.0";
    request.replace(request.find(from), from.size(), to);
    return request;
  }
  std::string args(const std::string& out = "out") const {
    return "bench " + dir.file("set") + " --robot " + dir.file("robot.cfg") + " -o " + dir.file(out) +
           " --time-limit 5 -q";
  }
  rsec::test::TempDir dir;
};

TEST_F(Bench, SolvesEveryProblemAndReportsEachClass) {
  const auto r = runRsec(args());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("| box | rrtconnect | 2 | 2 | 2 | 2 | 2 |"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("| shelf | rrtconnect | 2 | 2 | 2 | 2 | 2 |"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("benched 4 problems"), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(rsec::test::readText(dir.file("out/problems/box-0001.json")));
  EXPECT_TRUE(j["solved"].get<bool>());
  EXPECT_LE(j["simplified_length"].get<double>(), j["raw_length"].get<double>() + 1e-9);
  EXPECT_GT(j["collision_checks"].get<int>(), 0);
  EXPECT_TRUE(fs::exists(dir.file("out/bench.md")));
  // Two at a time: every problem still solved, each written once.
  const auto jobs = runRsec(args("out2") + " --jobs 2");
  ASSERT_EQ(jobs.code, 0) << jobs.output;
  EXPECT_NE(jobs.output.find("| box | rrtconnect | 2 | 2 | 2 | 2 | 2 |"), std::string::npos) << jobs.output;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.file("out2/problems")), fs::directory_iterator()), 4);
}

TEST_F(Bench, ABrokenProblemIsReportedAndExitsOne) {
  dir.write("set/shelf/scene0002.yaml", "world: {collision_objects: [{id: o, primitives: [{type: torus");
  std::string request = goalNear(rsec::test::kRequest);
  request.replace(request.find("position: -2.0"), 14, "position: 0.5");  // joint 4 beyond its upper limit
  dir.write("set/box/request0002.yaml", request);
  const auto r = runRsec(args());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("| shelf | rrtconnect | 2 | 1 |"), std::string::npos) << r.output;
  const auto broken = nlohmann::json::parse(rsec::test::readText(dir.file("out/problems/shelf-0002.json")));
  EXPECT_FALSE(broken["scene_loaded"].get<bool>());
  EXPECT_NE(broken["why"].get<std::string>().find("scene0002.yaml"), std::string::npos) << broken;
  const auto invalid = nlohmann::json::parse(rsec::test::readText(dir.file("out/problems/box-0002.json")));
  EXPECT_FALSE(invalid["goal_valid"].get<bool>());
  EXPECT_NE(invalid["why"].get<std::string>().find("panda_joint4"), std::string::npos) << invalid;
  EXPECT_EQ(runRsec("bench " + dir.file("nowhere") + " --robot " + dir.file("robot.cfg")).code, 2);
}

}  // namespace
