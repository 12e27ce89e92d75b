// rsec batch end to end on a tiny grid: files exist, numbers are sane, and a
// rerun skips the finished jobs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "files.h"
#include "worlds.h"

namespace {

int run(const std::string& args, std::string* output = nullptr) {
  // One log per command: ctest runs tests in parallel.
  const std::string log = std::filesystem::temp_directory_path() /
                          ("rsec-batch-test-" + std::to_string(std::hash<std::string>{}(args)) + ".log");
  const int status = std::system((std::string(RSEC_BINARY) + " " + args + " > " + log + " 2>&1").c_str());
  if (output) {
    std::ifstream in(log);
    *output = std::string(std::istreambuf_iterator<char>(in), {});
  }
  std::filesystem::remove(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<nlohmann::json> rows(const std::string& file) {
  std::vector<nlohmann::json> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line));
  return out;
}

// Every job records its figures under each query protocol; --report-only
// redraws the tables under another, naming it, from the same job files.
TEST(Batch, TablesUnderEachQueryProtocolFromOneRun) {
  rsec::test::TempDir dir;
  const std::string out = dir.file("p");
  const std::string args = "batch --quick --vertices 300 --scenarios easy --runs 1 --queries 15 --connectivity 40 "
                           "--drifts 0.1 --spanner-k 1 --out " + out;
  std::string log;
  ASSERT_EQ(run(args, &log), 0) << log;
  for (const auto& r : rows(out + "/quick-n300/results.jsonl")) {
    if (r["kind"] == "original") continue;
    for (const char* p : {"joined", "graph", "vertices"}) ASSERT_TRUE(r["by_protocol"].contains(p)) << r;
    EXPECT_EQ(r["by_protocol"]["joined"]["path_degradation"], r["comparison"]["path_degradation"]);
    if (r["kind"] == "spanner") {  // k = 1 keeps every edge: the same under every protocol
      EXPECT_DOUBLE_EQ(r["by_protocol"]["vertices"]["path_degradation"].get<double>(), 1.0);
    }
  }
  const std::string joined_csv = rsec::test::readText(out + "/quick-n300/results.csv");
  ASSERT_EQ(run(args + " --report-only --protocol vertices", &log), 0) << log;
  // Another protocol's report goes beside the joined one's, never over it.
  EXPECT_EQ(rsec::test::readText(out + "/quick-n300/results.csv"), joined_csv);
  EXPECT_NE(rsec::test::readText(out + "/quick-n300/results-vertices.csv"), joined_csv);
  const std::string tables = rsec::test::readText(out + "/tables-vertices.md");
  EXPECT_NE(tables.find("under the vertices query protocol"), std::string::npos) << tables;
  EXPECT_NE(rsec::test::readText(out + "/tables.md").find("under the joined query protocol"), std::string::npos);
  EXPECT_NE(run(args + " --report-only --protocol nearest", &log), 0) << log;
}

TEST(Batch, QuickGridProducesSaneTablesAndResumes) {
  rsec::test::TempDir dir;
  const std::string out = dir.file("b");
  const std::string args = "batch --quick --vertices 300 --scenarios easy --runs 1 --queries 15 --connectivity 40 "
                           "--drifts 0.02,0.1 --spanner-k 1,3 --jobs 1 --out " + out;
  std::string log;
  ASSERT_EQ(run(args, &log), 0) << log;
  EXPECT_NE(log.find("5 jobs run"), std::string::npos) << log;
  // Long jobs are not silent: PRM* and RSEC report under the job's name (one job at a time).
  EXPECT_NE(log.find("easy run 0 PRM* validating edges"), std::string::npos) << log;
  EXPECT_NE(log.find("easy-run0-rsec-deg_sum-d0.02 contracting"), std::string::npos) << log;
  // With two workers, the batch line carries each one's last figures instead.
  std::string concurrent;
  ASSERT_EQ(run("batch --quick --vertices 300 --scenarios easy --runs 1 --queries 15 --connectivity 40 --drifts 0.1 "
                "--spanner-k 1 --jobs 2 --out " + dir.file("c"), &concurrent), 0) << concurrent;
  EXPECT_NE(concurrent.find("now easy run 0 PRM* ("), std::string::npos) << concurrent;
  for (const char* f : {"/tables.md", "/quick-n300/results.csv", "/quick-n300/results.jsonl"})
    EXPECT_TRUE(std::filesystem::exists(out + f)) << f;

  double compression_low = 0, compression_high = 0;
  for (const auto& r : rows(out + "/quick-n300/results.jsonl")) {
    if (r["kind"] == "rsec") (r["parameters"]["drift"] == 0.02 ? compression_low : compression_high) = r["comparison"]["compression"];
    if (r["kind"] == "spanner" && r["parameters"]["k"] == 1) {
      EXPECT_DOUBLE_EQ(r["comparison"]["path_degradation"].get<double>(), 1.0);
      EXPECT_DOUBLE_EQ(r["comparison"]["compression"].get<double>(), 1.0);
    }
  }
  EXPECT_GT(compression_low, 1.0);
  EXPECT_GT(compression_high, compression_low);  // compression rises with the drift bound

  std::ifstream tables(out + "/tables.md");
  const std::string text((std::istreambuf_iterator<char>(tables)), {});
  EXPECT_NE(text.find("Table I (quick-n300 setting, deg_sum)"), std::string::npos) << text;
  EXPECT_NE(text.find("Table II"), std::string::npos);
  EXPECT_NE(text.find("(RSEC: deg_sum, d=0.1)"), std::string::npos) << "Table II defaults to the largest drift";
  EXPECT_NE(text.find("| easy | runs | 1 | 1 | 1 |"), std::string::npos) << text;

  ASSERT_EQ(run(args, &log), 0) << log;
  EXPECT_NE(log.find("0 jobs run, 5 results"), std::string::npos) << log;
  ASSERT_EQ(run(args + " --dry-run", &log), 0);
  EXPECT_NE(log.find("5 jobs, 0 to do"), std::string::npos) << log;

  // A truncated job file is not a result: the report says it skipped it, the
  // dry run counts it as to do, and a rerun redoes it.
  const std::string job = out + "/quick-n300/jobs/easy-run0-rsec-deg_sum-d0.1.json";
  const std::string whole = rsec::test::readText(job);
  std::ofstream(job) << whole.substr(0, whole.size() / 2);
  EXPECT_EQ(run(args + " --report-only", &log), 1) << log;
  EXPECT_NE(log.find("4 results"), std::string::npos) << log;
  EXPECT_NE(log.find("skipped " + job), std::string::npos) << log;
  ASSERT_EQ(run(args + " --dry-run", &log), 0);
  EXPECT_NE(log.find("5 jobs, 1 to do"), std::string::npos) << log;
  ASSERT_EQ(run(args, &log), 0) << log;
  EXPECT_NE(log.find("1 jobs run, 5 results"), std::string::npos) << log;
}

// Every method in one batch, compared in the methods table and the Pareto plots.
TEST(Batch, MethodsRunSideBySide) {
  rsec::test::TempDir dir;
  const std::string out = dir.file("m");
  const std::string common = "batch --quick --vertices 300 --scenarios easy --runs 1 --queries 15 --connectivity 40 "
                             "--drifts 0.08 --out " + out;
  std::string log;
  ASSERT_EQ(run(common + " --spanner-k 2 --methods rsec,spanner,hybrid,relaxed,spars2 --hybrid-k 3 --relax 3 "
                "--spars2-deltas 0.3 --spars2-max-failures 100", &log), 0) << log;
  EXPECT_NE(log.find("6 jobs run"), std::string::npos) << log;
  // The stretch guard on top: one more job, its own series.
  ASSERT_EQ(run(common + " --methods rsec --max-stretch 1.3", &log), 0) << log;
  EXPECT_NE(log.find("1 jobs run"), std::string::npos) << log;
  std::set<std::string> kinds;
  for (const auto& r : rows(out + "/quick-n300/results.jsonl")) {
    kinds.insert(r["kind"].get<std::string>());
    if (r["kind"] == "hybrid") {
      EXPECT_EQ(r["parameters"]["spanner_k"], 3);
    }
    if (r["kind"] == "relaxed") {
      EXPECT_EQ(r["parameters"]["relax"], 3);
      EXPECT_TRUE(r["stats"].contains("relaxed_contractions"));
    }
    if (r["kind"] == "spars2") {
      EXPECT_GT(r["collision_checks"].get<double>(), 0);
    }
  }
  EXPECT_EQ(kinds, (std::set<std::string>{"original", "rsec", "spanner", "hybrid", "relaxed", "spars2"}));
  EXPECT_TRUE(std::filesystem::exists(out + "/quick-n300/jobs/easy-run0-rsec-deg_sum-d0.08-g1.3.json"));
  const std::string text = rsec::test::readText(out + "/tables.md");
  for (const char* series : {"| easy | RSEC deg_sum |", "| easy | SPANNER |", "| easy | hybrid k=3 deg_sum |",
                             "| easy | relaxed n=3 s=1.5 deg_sum |", "| easy | RSEC deg_sum guard 1.3 |", "| easy | SPARS2 |"})
    EXPECT_NE(text.find(series), std::string::npos) << series << "\n" << text;
  EXPECT_TRUE(std::filesystem::exists(out + "/plots/pareto-quick-n300-easy.png"));
}

// --generator ompl: OMPL's PRMstar builds the originals, and the file, the
// job records and the tables say so; --profiles keeps each contraction job's attempts.
// Also --profiles and --simplify, which cost little on this roadmap.
TEST(Batch, OmplBuiltOriginalsAreNamedEverywhere) {
  rsec::test::TempDir dir;
  const std::string out = dir.file("o");
  std::string log;
  ASSERT_EQ(run("batch --quick --vertices 300 --scenarios easy --runs 1 --queries 15 --connectivity 40 --drifts 0.08 "
                "--spanner-k 2 --generator ompl --profiles --simplify --out " + out, &log), 0) << log;
  EXPECT_NE(log.find("3 jobs run"), std::string::npos) << log;
  const auto records = rows(out + "/quick-n300-ompl/results.jsonl");
  ASSERT_FALSE(records.empty());
  EXPECT_EQ(records[0]["kind"], "original");
  EXPECT_EQ(records[0]["original"]["setting"], "quick-n300-ompl");
  EXPECT_EQ(records[0]["original"]["prm"]["planner"], "ompl-prmstar") << records[0];
  std::string info;
  ASSERT_EQ(run("roadmap info " + out + "/roadmaps/easy-quick-n300-ompl-run0.h5", &info), 0) << info;
  EXPECT_NE(info.find("ompl_prmstar"), std::string::npos) << info;
  EXPECT_NE(rsec::test::readText(out + "/tables.md").find("Table I (quick-n300-ompl setting"), std::string::npos);
  // --profiles: the contracting job's attempts, none for the spanner.
  const auto profile = nlohmann::json::parse(rsec::test::readText(out + "/quick-n300-ompl/profiles/easy-run0-rsec-deg_sum-d0.08.json"));
  EXPECT_GT(profile.at("by_try").at(0).at("attempts").get<double>(), 0) << profile.dump().substr(0, 300);
  EXPECT_FALSE(std::filesystem::exists(out + "/quick-n300-ompl/profiles/easy-run0-spanner-k2.json"));
  // --simplify: the job compares the simplified paths too, and the tables show them.
  const auto job = nlohmann::json::parse(rsec::test::readText(out + "/quick-n300-ompl/jobs/easy-run0-spanner-k2.json"));
  const auto& simplified = job.at("simplified_comparison");
  EXPECT_GT(simplified.at("common_answered").get<double>(), 0) << simplified;
  EXPECT_NE(rsec::test::readText(out + "/tables.md").find("### Simplified paths (quick-n300-ompl setting)"),
            std::string::npos);
}

// A robot's scenario beside a rigid body's in one batch: its PRM* roadmap
// (OMPL's, in joint space), RSEC and SPANNER jobs, profiles and simplified
// paths, and its rows in the tables; the same job files with one job at a
// time as with two.
TEST(Batch, ARobotsScenarioRunsBesideARigidBodys) {
  rsec::test::TempDir dir;
  const std::string args = "batch --quick --vertices 100 --scenarios panda_shelf,easy --runs 1 --queries 10 "
                           "--connectivity 20 --drifts 0.32 --spanner-k 2 --generator ompl --profiles --simplify --out ";
  std::string log;
  ASSERT_EQ(run(args + dir.file("a") + " --jobs 1", &log), 0) << log;
  EXPECT_NE(log.find("6 jobs run"), std::string::npos) << log;
  ASSERT_EQ(run(args + dir.file("b") + " --jobs 2", &log), 0) << log;
  const std::string jobs = "/quick-n100-ompl/jobs/";
  for (const char* id : {"panda_shelf-run0-original", "panda_shelf-run0-rsec-deg_sum-d0.32", "panda_shelf-run0-spanner-k2"}) {
    auto a = nlohmann::json::parse(rsec::test::readText(dir.file("a") + jobs + id + ".json"));
    auto b = nlohmann::json::parse(rsec::test::readText(dir.file("b") + jobs + id + ".json"));
    EXPECT_EQ(a["original"]["vertices"], b["original"]["vertices"]) << id;
    EXPECT_EQ(a.value("comparison", nlohmann::json()), b.value("comparison", nlohmann::json())) << id;
  }
  const auto rsec_job = nlohmann::json::parse(rsec::test::readText(dir.file("a") + jobs + "panda_shelf-run0-rsec-deg_sum-d0.32.json"));
  EXPECT_GT(rsec_job["comparison"]["compression"].get<double>(), 2.0) << rsec_job;
  EXPECT_GT(rsec_job.at("simplified_comparison").at("common_answered").get<double>(), 0);
  EXPECT_TRUE(std::filesystem::exists(dir.file("a") + "/quick-n100-ompl/profiles/panda_shelf-run0-rsec-deg_sum-d0.32.json"));
  const std::string tables = rsec::test::readText(dir.file("a") + "/tables.md");
  EXPECT_NE(tables.find("| panda_shelf | compression factor |"), std::string::npos) << tables;
  std::string info;
  ASSERT_EQ(run("roadmap info " + dir.file("a") + "/roadmaps/panda_shelf-quick-n100-ompl-run0.h5", &info), 0) << info;
  EXPECT_NE(info.find("state space  R7"), std::string::npos) << info;
}

TEST(Batch, QuickKeepsWhatTheUserGave) {
  rsec::test::TempDir dir;
  const std::string args = "batch --quick --scenarios easy --drifts 0.1 --spanner-k 1 --dry-run --out " + dir.file("q");
  std::string log;
  ASSERT_EQ(run(args + " --runs 5", &log), 0) << log;
  EXPECT_NE(log.find("15 jobs"), std::string::npos) << log;  // 5 runs x (original, RSEC, SPANNER), even if 5 is the default
  ASSERT_EQ(run(args, &log), 0) << log;
  EXPECT_NE(log.find("6 jobs"), std::string::npos) << log;  // --quick's 2 runs
}

TEST(Batch, NonsenseOptionsExitTwo) {
  rsec::test::TempDir dir;
  EXPECT_EQ(run("batch --runs 0 --out " + dir.file("x")), 2);
  EXPECT_EQ(run("batch --drifts 0.1,-1 --out " + dir.file("x")), 2);
  EXPECT_EQ(run("batch --heuristics best --out " + dir.file("x")), 2);
  EXPECT_EQ(run("batch --methods rsec,best --out " + dir.file("x")), 2);
  EXPECT_EQ(run("batch --methods spars2 --spars2-deltas 0 --out " + dir.file("x")), 2);
  EXPECT_EQ(run("batch --methods greedy_spanner --greedy-stretches 0.5 --out " + dir.file("x")), 2);
  EXPECT_EQ(run("batch --methods relaxed --relax 0 --out " + dir.file("x")), 2);
  EXPECT_EQ(run("batch --max-stretch 0.5 --out " + dir.file("x")), 2);
  EXPECT_FALSE(std::filesystem::exists(dir.file("x")));
}

}  // namespace
