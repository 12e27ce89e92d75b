// The batch's side of the methods: curves, places along them, the paper's
// points, and a method without a batch entry run at its defaults.
#include "batch/batch_methods.h"

#include <gtest/gtest.h>

#include <map>

#include "batch/batch_plan.h"
#include "method_settings.h"

namespace rsec::app {
namespace {

using test::settingsOf;

TEST(BatchMethods, SeriesAndPlaceAlongTheCurveComeFromTheSweep) {
  const Settings hybrid = settingsOf("hybrid", {{"spanner_k", "3"}, {"drift", "0.04"}, {"max_stretch", "1.5"}});
  EXPECT_EQ(seriesOf(hybrid), "hybrid k=3 deg_sum guard 1.5");
  EXPECT_EQ(alongOf(hybrid), 0.04);
  EXPECT_EQ(seriesOf(settingsOf("rsec", {{"reinsert", "changed"}})), "RSEC deg_sum changed");
  EXPECT_EQ(seriesOf(settingsOf("rsec", {{"repair_stretch", "1.2"}})), "RSEC deg_sum repair 1.2");
  EXPECT_EQ(alongOf(settingsOf("spanner", {{"k", "6"}})), 6);
}

TEST(BatchMethods, ThePaperPointsAreRsecAndSpannerAsThePaperRanThem) {
  const auto plain = paperRsecPoint(settingsOf("rsec", {{"drift", "0.08"}, {"heuristic", "fifo"}}));
  ASSERT_TRUE(plain);
  EXPECT_EQ(plain->heuristic, "fifo");
  EXPECT_EQ(plain->drift, 0.08);
  EXPECT_FALSE(paperRsecPoint(settingsOf("rsec", {{"max_stretch", "1.5"}})));
  EXPECT_FALSE(paperRsecPoint(settingsOf("rsec", {{"reinsert", "changed"}})));
  EXPECT_FALSE(paperRsecPoint(settingsOf("relaxed", {})));
  EXPECT_EQ(paperSpannerK(settingsOf("spanner", {{"k", "4"}})), 4);
  EXPECT_FALSE(paperSpannerK(settingsOf("greedy_spanner", {})));
}

TEST(BatchMethods, TheCostModelReadsTheSettings) {
  const CostInputs in{5000, 20, 1e6};
  EXPECT_EQ(costOf(settingsOf("rsec", {{"drift", "0.16"}}), in), 5e6);
  EXPECT_DOUBLE_EQ(costOf(settingsOf("rsec", {{"drift", "0.01"}}), in), 5e6 * 0.2);
  EXPECT_EQ(costOf(settingsOf("spanner", {}), in), 0);
}

}  // namespace
}  // namespace rsec::app
