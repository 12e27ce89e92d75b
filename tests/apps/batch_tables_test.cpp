// The batch's text outputs from hand-made rows.
#include "batch_tables.h"

#include <gtest/gtest.h>

namespace rsec::app {
namespace {

JobResult denseOriginal() {
  JobResult r;
  r.setting = "dense", r.scenario = "cubicles", r.kind = "original";
  r.vertices = r.original_vertices = 20000, r.edges = r.original_edges = 1203164;
  r.sparsify_seconds = 313.1428908, r.collision_checks = 83481589, r.connectivity = 1, r.original_length = 377.87;
  return r;
}

TEST(BatchTables, CsvKeepsLargeCountsExact) {
  const std::string text = csv({{nlohmann::json::object(), denseOriginal()}});
  EXPECT_NE(text.find(",20000,1203164,"), std::string::npos) << text;
  EXPECT_NE(text.find(",313.1428908,83481589,"), std::string::npos) << text;
}

TEST(BatchTables, TableOneMarksMissingDriftsAndCountsRuns) {
  JobResult rsec = denseOriginal();
  rsec.kind = "rsec", rsec.heuristic = "deg_sum", rsec.drift = 0.1, rsec.vertices = 299, rsec.edges = 3300;
  rsec.compression = 318.92, rsec.degradation = 1.078;
  JobResult other = rsec;
  other.scenario = "easy", other.drift = 0.2;
  const std::string text = tableOne({{{}, denseOriginal()}, {{}, rsec}, {{}, other}}, "dense", "deg_sum");
  EXPECT_NE(text.find("| cubicles | average path length | 377.9 | 107.8% | - |"), std::string::npos) << text;
  EXPECT_NE(text.find("| cubicles | compression factor | 1 | 318.92 | - |"), std::string::npos) << text;
  EXPECT_NE(text.find("| cubicles | vertices | 20000 | 1.5% | - |"), std::string::npos) << text;
  EXPECT_NE(text.find("| cubicles | runs | 1 | 1 | 0 |"), std::string::npos) << text;
}

// The best compression within each path-length bound, per method; the goal
// column also needs the worst query and the connectivity.
TEST(BatchTables, MethodsTablePicksTheBestPointWithinEachBound) {
  const auto point = [](std::string kind, double sweep, double compression, double degradation, double worst) {
    JobResult r = denseOriginal();
    r.kind = std::move(kind), r.heuristic = "deg_sum", r.drift = r.k = r.delta = sweep;
    r.compression = compression, r.degradation = degradation, r.worst_ratio = worst;
    return std::pair{nlohmann::json::object(), r};
  };
  const std::string text = methodsTable({{{}, denseOriginal()},
                                         point("rsec", 0.01, 3, 1.005, 1.2),
                                         point("rsec", 0.04, 9, 1.018, 1.6),
                                         point("rsec", 0.16, 800, 1.13, 2.1),
                                         point("spars2", 0.25, 120, 1.019, 1.4)},
                                        "dense");
  EXPECT_NE(text.find("| cubicles | RSEC deg_sum | 3.0 (100.5%, worst 1.20) | 9.0 (101.8%, worst 1.60) | 9.0 "
                      "(101.8%, worst 1.60) | 3.0 (100.5%, worst 1.20) |"), std::string::npos) << text;
  EXPECT_NE(text.find("| cubicles | SPARS2 | - | 120.0 (101.9%, worst 1.40) |"), std::string::npos) << text;
  EXPECT_EQ(methodsTable({{{}, denseOriginal()}}, "dense"), "");
}

TEST(BatchTables, TableTwoPutsNormalFirstAndMarksMissingSettings) {
  JobResult normal = denseOriginal();
  normal.setting = "normal", normal.scenario = "easy";
  const std::string text = tableTwo({{{}, denseOriginal()}, {{}, normal}}, 0.16);
  EXPECT_NE(text.find("| scenario | normal PRM* | normal RSEC | dense PRM* | dense RSEC |"), std::string::npos) << text;
  EXPECT_NE(text.find("| cubicles | - | - | 100.0% | - |"), std::string::npos) << text;
  EXPECT_NE(text.find("| easy | 100.0% | - | - | - |"), std::string::npos) << text;
}

}  // namespace
}  // namespace rsec::app
