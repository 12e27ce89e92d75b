// Roadmaps in a changed scene, on every built-in with an obstacle added:
// revalidation is the same at any thread count and leaves an unchanged
// scene's roadmap as it is; lazy planning gives the revalidated roadmap's
// paths, on the PRM* roadmap and on RSEC's sparse one.
#include <gtest/gtest.h>

#include "roadmaps.h"
#include "threads.h"
#include "rsec/core/contraction/rsec.h"
#include "rsec/core/evaluation/evaluation.h"
#include "rsec/core/graph/roadmap_check.h"
#include "rsec/core/prm/prm_star.h"
#include "rsec/core/revalidation/lazy_querier.h"
#include "rsec/core/revalidation/revalidation.h"
#include "rsec/io/scenario_file.h"
#include "rsec/parallel/tbb_executor.h"

namespace rsec {
namespace {

const SerialExecutor kSerial;
const TbbExecutor kTbb;

// The built-in with a box in the middle of its bounds, a fifth of their extent on each side.
Scenario withBox(const std::string& name) {
  const ScenarioFile f = parseScenarioFile(resolveScenarioPath(name));
  ScenarioMeshes meshes = loadScenarioMeshes(f);
  const Eigen::Vector3d centre = (f.volume.min + f.volume.max) / 2, half = (f.volume.max - f.volume.min) / 10;
  meshes.world.append(makeBox(centre - half, centre + half));
  return scenarioOf(f, meshes, EndpointCheck::Skip);
}

class ChangedScene : public ::testing::TestWithParam<const char*> {
 protected:
  Scenario own = loadScenario(GetParam());
  Scenario changed = withBox(GetParam());
  Roadmap original = [this] {
    PrmSettings st;
    st.vertices = 200;
    return PrmStar(own, st, kSerial).build();
  }();
  Roadmap sparse = [this] {
    RsecSettings st;
    st.drift = 0.08;
    return Rsec(own, st, kSerial).run(original).compacted();
  }();
};

TEST_P(ChangedScene, RevalidationIsTheSameAtAnyThreadCountAndKeepsAnUnchangedRoadmap) {
  test::expectIdentical(revalidate(own, original, kTbb).roadmap, original);
  for (const Roadmap* g : {&original, &sparse}) {
    const auto serial = revalidate(changed, *g, kSerial, {.repair = true});
    EXPECT_GT(serial.figures.lost_edges, 0u);
    EXPECT_TRUE(checkRoadmap(changed, serial.roadmap, kSerial).empty());
    for (int threads : {1, 2}) {
      SCOPED_TRACE(threads);
      test::expectIdentical(serial.roadmap,
                            test::withThreads(threads, [&] { return revalidate(changed, *g, kTbb, {.repair = true}); }).roadmap);
    }
  }
}

TEST_P(ChangedScene, LazyPlanningGivesTheRevalidatedRoadmapsPaths) {
  for (const Roadmap* g : {&original, &sparse}) {
    LazyQuerier lazy(changed, *g);
    const Roadmap revalidated = revalidate(changed, *g, kTbb).roadmap;
    const RoadmapQuerier eager(changed, revalidated, kTbb, CertificateMode::Off, lazy.k());
    std::size_t answered = 0;
    for (const Query& q : drawQueries(changed, 20, 7)) {
      const auto a = lazy.planStates(q), b = eager.planStates(q);
      ASSERT_EQ(a.has_value(), b.has_value());
      if (!a) continue;
      ++answered;
      ASSERT_EQ(a->size(), b->size());
      for (std::size_t i = 0; i < a->size(); ++i) EXPECT_TRUE(test::sameState((*a)[i], (*b)[i]));
    }
    EXPECT_GT(answered, 5u);
  }
}

INSTANTIATE_TEST_SUITE_P(BuiltIns, ChangedScene, ::testing::Values("easy", "cubicles", "bugtrap", "alpha"));

}  // namespace
}  // namespace rsec
