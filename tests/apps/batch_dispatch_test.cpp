// Who runs which job in an MPI batch (JobDispatcher) and how --shard splits
// the job list, on hand-made plans.
#include "batch/batch_dispatch.h"

#include <gtest/gtest.h>

#include <set>

#include "rsec/core/base/settings_error.h"

namespace {

using rsec::app::DispatchJob;
using rsec::app::JobDispatcher;
using rsec::app::JobRef;
using Kind = JobDispatcher::Answer::Kind;

// Two runs, each an Original (cost 10) and two RSEC jobs (cost 30 and 20).
std::vector<DispatchJob> twoRuns() {
  std::vector<DispatchJob> jobs;
  for (std::size_t r = 0; r < 2; ++r) {
    jobs.push_back({{r, 0}, 10, true});
    jobs.push_back({{r, 1}, 30, false});
    jobs.push_back({{r, 2}, 20, false});
  }
  return jobs;
}

TEST(JobDispatcher, RunsWaitForTheirRoadmapThenGoLargestFirst) {
  JobDispatcher d(twoRuns(), {false, false}, 3);
  // Only the Originals are ready: they build the roadmaps.
  EXPECT_EQ(d.next(0).job, (JobRef{0, 0}));
  EXPECT_EQ(d.next(1).job, (JobRef{1, 0}));
  EXPECT_EQ(d.next(2).kind, Kind::Wait);
  d.finished(1, true);  // run 1's roadmap is on disk
  EXPECT_EQ(d.next(2).job, (JobRef{1, 1}));
  EXPECT_EQ(d.next(1).job, (JobRef{1, 2}));
  d.finished(0, true);
  EXPECT_EQ(d.next(0).job, (JobRef{0, 1}));
  d.finished(2, true);
  EXPECT_EQ(d.next(2).job, (JobRef{0, 2}));
  for (unsigned r : {0u, 1u, 2u}) d.finished(r, true);
  EXPECT_FALSE(d.everyRankStopped());
  for (unsigned r : {0u, 1u, 2u}) EXPECT_EQ(d.next(r).kind, Kind::Stop);
  EXPECT_TRUE(d.everyRankStopped());
  EXPECT_EQ(d.done(), 6u);
  EXPECT_TRUE(d.lostJobs().empty());
}

TEST(JobDispatcher, CachedRoadmapsNeedNoBuilder) {
  JobDispatcher d(twoRuns(), {true, false}, 1);
  EXPECT_EQ(d.next(0).job, (JobRef{0, 1}));  // run 0's largest, before any Original
}

TEST(JobDispatcher, ADeadBuildersRunIsBuiltAgainByItsOtherJobs) {
  JobDispatcher d(twoRuns(), {false, false}, 3);
  ASSERT_EQ(d.next(1).job, (JobRef{0, 0}));
  ASSERT_EQ(d.next(2).job, (JobRef{1, 0}));
  d.lost(1);  // died building run 0's roadmap
  EXPECT_EQ(d.lostJobs(), std::vector<JobRef>{(JobRef{0, 0})});
  EXPECT_FALSE(d.alive(1));
  EXPECT_EQ(d.next(0).job, (JobRef{0, 1}));  // builds run 0's roadmap itself
  EXPECT_EQ(d.next(2).kind, Kind::Wait);     // no job of a run being built
  d.finished(0, true);
  d.finished(2, true);
  EXPECT_EQ(d.next(0).job, (JobRef{1, 1}));
  EXPECT_EQ(d.deadRanks(), 1u);
}

TEST(JobDispatcher, AFailedJobStopsTheHandingOut) {
  JobDispatcher d(twoRuns(), {true, true}, 2);
  ASSERT_EQ(d.next(0).kind, Kind::Run);
  const JobRef second = d.next(1).job;
  d.finished(1, false);
  EXPECT_EQ(d.failure(), second);
  EXPECT_EQ(d.next(1).kind, Kind::Stop);
  d.finished(0, true);
  EXPECT_EQ(d.next(0).kind, Kind::Stop);
  EXPECT_TRUE(d.everyRankStopped());
}

TEST(Shard, ParsesIOverNAndRefusesTheRest) {
  EXPECT_EQ(rsec::app::parseShard("3/4").index, 3u);
  EXPECT_EQ(rsec::app::parseShard("3/4").count, 4u);
  for (const char* bad : {"4/4", "1", "/2", "1/", "-1/2", "a/b", "1/0", "1/2/3", " 1/2"})
    EXPECT_THROW(rsec::app::parseShard(bad), rsec::SettingsError) << bad;
}

TEST(Shard, SplitsEveryJobOnceAndBalancesTheCost) {
  rsec::app::BatchSettings s;
  s.setting = "quick";
  s.scenarios = {"easy"};
  s.runs = 3;
  s.sweeps = {{"drifts", {"0.01", "0.02", "0.04"}}, {"spanner-k", {"2"}}};
  const std::vector<rsec::app::BatchRun> plan = rsec::app::planBatch(s);
  ASSERT_EQ(plan.size(), 3u);
  ASSERT_EQ(plan[0].jobs.size(), 5u);
  for (unsigned n : {1u, 2u, 3u, 5u}) {
    s.shard.count = n;
    std::multiset<std::pair<std::size_t, std::size_t>> seen;
    std::vector<double> load;
    for (unsigned i = 0; i < n; ++i) {
      s.shard.index = i;
      double cost = 0;
      for (const JobRef j : rsec::app::shardJobs(plan, s)) {
        seen.insert({j.run, j.job});
        cost += rsec::app::estimatedChecks(plan[j.run].jobs[j.job], s);
      }
      load.push_back(cost);
    }
    EXPECT_EQ(seen.size(), 15u) << n;
    EXPECT_EQ(std::set(seen.begin(), seen.end()).size(), 15u) << n;  // once each
    // Greedy largest-first: no shard exceeds another by more than the costliest job.
    const auto [lo, hi] = std::minmax_element(load.begin(), load.end());
    s.shard.index = 0;
    double costliest = 0;
    for (const auto& job : plan[0].jobs) costliest = std::max(costliest, rsec::app::estimatedChecks(job, s));
    EXPECT_LE(*hi - *lo, costliest + 1e-9) << n;
  }
}

// The cost model puts large drifts first (they take longest), so the
// costliest job of a run does not start last.
TEST(BatchPlan, LargeDriftJobsAreEstimatedCostlier) {
  rsec::app::BatchSettings s;
  s.setting = "dense";
  s.scenarios = {"easy"};
  s.runs = 1;
  s.sweeps = {{"drifts", {"0.01", "0.04", "0.16"}}, {"spanner-k", {"2"}}};
  const auto plan = rsec::app::planBatch(s);
  ASSERT_EQ(plan[0].jobs.size(), 5u);  // original, RSEC at three drifts, the spanner
  const auto cost = [&](std::size_t j) { return rsec::app::estimatedChecks(plan[0].jobs[j], s); };
  EXPECT_LT(cost(1), cost(2));
  EXPECT_LT(cost(2), cost(3));
  EXPECT_GT(cost(1), cost(4));  // even the smallest drift costs more than the spanner
}

}  // namespace
