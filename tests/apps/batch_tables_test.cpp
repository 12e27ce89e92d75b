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
