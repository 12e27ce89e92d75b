// The batch's text outputs from hand-made rows.
#include "batch/batch_tables.h"

#include <gtest/gtest.h>

#include <map>

namespace rsec::app {
namespace {

JobRecord denseOriginal() {
  JobRecord r;
  r.original.setting = "dense", r.original.scenario = "cubicles";
  r.original.vertices = 20000, r.original.edges = 1203164;
  r.generate_seconds = 313.1428908, r.generate_collision_checks = 83481589;
  r.original.connectivity = 1, r.original.mean_length = 377.87;
  return r;
}

// A sparsifying job of `method` with `params` on the dense original.
JobRecord sparse(const std::string& method, const std::map<std::string, std::string>& params) {
  JobRecord r = denseOriginal();
  r.method = &methodNamed(method);
  Settings s = r.method->defaults();
  for (const auto& [name, text] : params) r.method->set(s, name, text);
  r.settings = s;
  r.evaluation.connectivity = 1;
  return r;
}

TEST(BatchTables, CsvKeepsLargeCountsExact) {
  const std::string text = csv({{nlohmann::json::object(), denseOriginal()}});
  EXPECT_NE(text.find(",20000,1203164,"), std::string::npos) << text;
  EXPECT_NE(text.find(",313.1428908,83481589,"), std::string::npos) << text;
}

TEST(BatchTables, TableOneMarksMissingDriftsAndCountsRuns) {
  JobRecord rsec = sparse("rsec", {{"drift", "0.1"}});
  rsec.evaluation.vertices = 299, rsec.evaluation.edges = 3300;
  rsec.comparison.compression = 318.92, rsec.comparison.path_degradation = 1.078;
  JobRecord other = sparse("rsec", {{"drift", "0.2"}});
  other.original.scenario = "easy";
  JobRecord guarded = sparse("rsec", {{"drift", "0.1"}, {"max_stretch", "1.5"}});  // not the paper's RSEC
  guarded.comparison.compression = 5;
  const std::string text =
      tableOne({{{}, denseOriginal()}, {{}, rsec}, {{}, other}, {{}, guarded}}, "dense", "deg_sum");
  EXPECT_NE(text.find("| cubicles | average path length | 377.9 | 107.8% | - |"), std::string::npos) << text;
  EXPECT_NE(text.find("| cubicles | compression factor | 1 | 318.92 | - |"), std::string::npos) << text;
  EXPECT_NE(text.find("| cubicles | vertices | 20000 | 1.5% | - |"), std::string::npos) << text;
  EXPECT_NE(text.find("| cubicles | runs | 1 | 1 | 0 |"), std::string::npos) << text;
}

// The best compression within each path-length bound, per method; the goal
// column also needs the worst query and the connectivity.
TEST(BatchTables, MethodsTablePicksTheBestPointWithinEachBound) {
  const auto point = [](std::string method, std::string param, std::string value, double compression,
                        double degradation, double worst) {
    JobRecord r = sparse(method, {{param, value}});
    r.comparison.compression = compression, r.comparison.path_degradation = degradation;
    r.comparison.worst_query_ratio = worst, r.comparison.p95_query_ratio = 1.1, r.comparison.worst_long_query_ratio = 1.05;
    r.comparison.queries = {{0, 100, 110}};
    return std::pair{nlohmann::json::object(), r};
  };
  const std::string text = methodsTable({{{}, denseOriginal()},
                                         point("rsec", "drift", "0.01", 3, 1.005, 1.2),
                                         point("rsec", "drift", "0.04", 9, 1.018, 1.6),
                                         point("rsec", "drift", "0.16", 800, 1.13, 2.1),
                                         point("spars2", "sparse_delta", "0.25", 120, 1.019, 1.4)},
                                        "dense");
  EXPECT_NE(text.find("| cubicles | RSEC deg_sum | 3.0 (100.5%, p95 1.10, worst 1.20, long 1.05) | 9.0 (101.8%, p95 "
                      "1.10, worst 1.60, long 1.05) | 9.0 (101.8%, p95 1.10, worst 1.60, long 1.05) | 3.0 (100.5%, "
                      "p95 1.10, worst 1.20, long 1.05) |"), std::string::npos) << text;
  EXPECT_NE(text.find("| cubicles | SPARS2 | - | 120.0 (101.9%, p95 1.10, worst 1.40, long 1.05) |"), std::string::npos)
      << text;
  EXPECT_EQ(methodsTable({{{}, denseOriginal()}}, "dense"), "");
}

// Runs whose job files hold no per-query lengths (before rsec 0.3) leave the
// 95th percentile and the worst long query to the runs that have them.
TEST(BatchTables, PerQueryFiguresAverageOnlyTheRunsThatHaveThem) {
  JobRecord old = sparse("rsec", {{"drift", "0.16"}});
  old.comparison.compression = 20, old.comparison.path_degradation = 1.0, old.comparison.worst_query_ratio = 2.0;
  JobRecord recent = old;
  recent.original.run = 1, recent.comparison.worst_query_ratio = 1.0;
  recent.comparison.p95_query_ratio = 1.3, recent.comparison.worst_long_query_ratio = 1.2;
  recent.comparison.queries = {{0, 100, 130}};
  const BatchRows rows{{{}, denseOriginal()}, {{}, old}, {{}, recent}};
  const std::string methods = methodsTable(rows, "dense");
  EXPECT_NE(methods.find("20.0 (100.0%, p95 1.30, worst 1.50, long 1.20) |"), std::string::npos) << methods;
  const std::string table = csv(rows);
  EXPECT_NE(table.find(",20,1,0,,2,,"), std::string::npos) << table;  // old: p95 and long unknown
  EXPECT_NE(table.find(",20,1,0,1.3,1,1.2,"), std::string::npos) << table;
}

// batch --simplify: the simplified figures beside the raw ones, in the CSV,
// their own table and the methods table's simplified goal; absent without.
TEST(BatchTables, SimplifiedComparisonsAppearWhereTheyWereMeasured) {
  JobRecord r = sparse("rsec", {{"drift", "0.16"}});
  r.comparison.compression = 60, r.comparison.path_degradation = 1.015, r.comparison.worst_query_ratio = 2.1;
  Comparison simplified;
  simplified.path_degradation = 1.008, simplified.p95_query_ratio = 1.12, simplified.worst_query_ratio = 1.31;
  r.simplified = simplified;
  JobRecord raw = sparse("rsec", {{"drift", "0.04"}});
  raw.comparison.compression = 5, raw.comparison.path_degradation = 1.005, raw.comparison.worst_query_ratio = 1.2;
  const BatchRows rows{{{}, denseOriginal()}, {{}, r}, {{}, raw}};
  EXPECT_NE(simplifiedTable(rows, "dense").find("| cubicles | RSEC deg_sum | 0.16 | 60.00 | 101.5% | 2.10 | 100.8% | "
                                                "1.12 | 1.31 | 1 |"),
            std::string::npos)
      << simplifiedTable(rows, "dense");
  EXPECT_EQ(simplifiedTable(rows, "dense").find("| 0.04 |"), std::string::npos);
  EXPECT_EQ(simplifiedTable({{{}, denseOriginal()}, {{}, raw}}, "dense"), "");
  const std::string methods = methodsTable(rows, "dense");
  EXPECT_NE(methods.find("worst 1.20, long -) | 60.0 (101.5%, p95 -, worst 2.10, long -, simplified worst 1.31) |\n"),
            std::string::npos)
      << methods;
  const std::string table = csv(rows);
  EXPECT_NE(table.find(",1.008,1.12,1.31\n"), std::string::npos) << table;
  EXPECT_NE(table.find(",,\n"), std::string::npos) << table;
}

TEST(BatchTables, TableTwoPutsNormalFirstAndMarksMissingSettings) {
  JobRecord normal = denseOriginal();
  normal.original.setting = "normal", normal.original.scenario = "easy";
  const std::string text = tableTwo({{{}, denseOriginal()}, {{}, normal}}, 0.16);
  EXPECT_NE(text.find("| scenario | normal PRM* | normal RSEC | dense PRM* | dense RSEC |"), std::string::npos) << text;
  EXPECT_NE(text.find("| cubicles | - | - | 100.0% | - |"), std::string::npos) << text;
  EXPECT_NE(text.find("| easy | 100.0% | - | - | - |"), std::string::npos) << text;
}

}  // namespace
}  // namespace rsec::app
