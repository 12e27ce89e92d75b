// rsec plan end to end: the scenario's query, a file of queries answered in
// parallel (the same answers at one thread), OMPL's simplifier, and the
// errors: an end in collision names its query (exit 1), malformed input
// names the line (exit 2, nothing written).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "command.h"
#include "files.h"
#include "rsec/core/evaluation/evaluation.h"
#include "rsec/core/motion/local_planner.h"
#include "rsec/io/scenario_file.h"

namespace rsec {
namespace {

using test::runRsec;

State stateOf(double x, double y, double z, double qx, double qy, double qz, double qw) {
  State s;
  s.t = {x, y, z};
  s.q = Eigen::Quaterniond(qw, qx, qy, qz);
  return s;
}

std::vector<State> matrixStates(const std::string& text) {
  std::vector<State> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream l(line);
    double x, y, z, qx, qy, qz, qw;
    if (l >> x >> y >> z >> qx >> qy >> qz >> qw) out.push_back(stateOf(x, y, z, qx, qy, qz, qw));
  }
  return out;
}

std::string line(const State& s) {
  std::ostringstream o;
  o.precision(17);
  o << s.t.x() << ' ' << s.t.y() << ' ' << s.t.z() << ' ' << s.q.x() << ' ' << s.q.y() << ' ' << s.q.z() << ' ' << s.q.w();
  return o.str();
}

void expectValidPath(const Scenario& s, const std::vector<State>& path, const Query& q) {
  ASSERT_GE(path.size(), 2u);
  EXPECT_LT((path.front().t - q.start.t).norm(), 1e-9);
  EXPECT_LT((path.back().t - q.goal.t).norm(), 1e-9);
  const LocalPlanner planner(s.space, *s.world);
  for (std::size_t i = 1; i < path.size(); ++i) EXPECT_TRUE(planner.motionValid(path[i - 1], path[i])) << i;
}

class Plan : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    roadmap_ = dir_->file("easy.h5");
    ASSERT_EQ(runRsec("generate -s easy -n 600 -q -o " + roadmap_).code, 0);
  }
  static void TearDownTestSuite() { delete dir_; }
  static test::TempDir* dir_;
  static std::string roadmap_;
  Scenario s = loadScenario("easy");
};
test::TempDir* Plan::dir_ = nullptr;
std::string Plan::roadmap_;

TEST_F(Plan, TheScenariosQueryAndItsSimplification) {
  const auto r = runRsec("plan " + roadmap_ + " -o " + dir_->file("raw.txt"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("planned 1 of 1 queries"), std::string::npos) << r.output;
  const auto raw = matrixStates(test::readText(dir_->file("raw.txt")));
  expectValidPath(s, raw, {s.start, s.goal});
  ASSERT_EQ(runRsec("plan " + roadmap_ + " --simplify --json " + dir_->file("simple.json")).code, 0);
  const auto j = nlohmann::json::parse(test::readText(dir_->file("simple.json")));
  std::vector<State> simple;
  for (const auto& v : j["queries"][0]["states"])
    simple.push_back(stateOf(v[0], v[1], v[2], v[3], v[4], v[5], v[6]));
  expectValidPath(s, simple, {s.start, s.goal});
  double raw_length = 0;
  for (std::size_t i = 1; i < raw.size(); ++i) raw_length += SE3Space::distance(raw[i - 1], raw[i]);
  EXPECT_LE(j["queries"][0]["length"].get<double>(), raw_length + 1e-9);
  EXPECT_EQ(j["queries"][0]["roadmap_vertices"].get<std::size_t>(), raw.size() - 2);
}

TEST_F(Plan, AFileOfQueriesInParallelAsAtOneThreadAndAnEndInCollisionNamed) {
  std::mt19937_64 rng(5);
  std::vector<State> valid, invalid;
  while (valid.size() < 6 || invalid.empty()) {
    const State q = s.space.sampleUniform(rng);
    (s.world->isValid(q) ? valid : invalid).push_back(q);
  }
  const std::string file = dir_->file("queries.txt");
  std::ofstream(file) << "# start, then goal\n"
                      << line(valid[0]) << ' ' << line(valid[1]) << "\n\n"
                      << line(invalid[0]) << ' ' << line(valid[2]) << '\n'
                      << line(valid[3]) << "  " << line(valid[4]) << '\n';
  const auto two = runRsec("plan " + roadmap_ + " --query-file " + file + " --json " + dir_->file("two.json"));
  EXPECT_EQ(two.code, 1) << two.output;
  EXPECT_NE(two.output.find("query 1: the start is in collision"), std::string::npos) << two.output;
  EXPECT_NE(two.output.find("planned 2 of 3 queries"), std::string::npos) << two.output;
  const auto one = runRsec("--threads 1 plan " + roadmap_ + " --query-file " + file + " --json " + dir_->file("one.json"));
  EXPECT_EQ(one.code, 1);
  auto a = nlohmann::json::parse(test::readText(dir_->file("two.json"))),
       b = nlohmann::json::parse(test::readText(dir_->file("one.json")));
  for (auto* j : {&a, &b})
    for (auto& q : (*j)["queries"]) q.erase("seconds");
  EXPECT_EQ(a, b);
  EXPECT_FALSE(a["queries"][1]["answered"].get<bool>());
  for (int i : {0, 2}) {
    ASSERT_TRUE(a["queries"][i]["answered"].get<bool>()) << a["queries"][i];
  }
}

TEST_F(Plan, MalformedInputNamesTheLineAndWritesNothing) {
  const std::string bad = dir_->file("bad.txt"), out = dir_->file("never.json");
  std::ofstream(bad) << "0 0 0 0 0 0 1 1 1 1 0 0 0 1\n0 0 0 0 0 0 1 1 1 x 0 0 0 1\n";
  for (const auto& [args, says] : std::vector<std::pair<std::string, std::string>>{
           {"--query-file " + bad, "line 2: 'x' is not a number"},
           {"--start 0,0,0,0,0,1", "--start: 6 numbers, expected 7"},
           {"--start 0,0,0,0,0,0,2", "--start: the quaternion (qx qy qz qw) has norm 2"},
           {"--query-file " + dir_->file("missing.txt"), "missing.txt"}}) {
    const auto r = runRsec("plan " + roadmap_ + " " + args + " --json " + out);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(says), std::string::npos) << args << "\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

}  // namespace
}  // namespace rsec
