// Lazy planning in a changed scene: the path of the revalidated roadmap,
// found by checking only what the searches use.
#include <gtest/gtest.h>

#include "roadmaps.h"
#include "rsec/core/evaluation/evaluation.h"
#include "rsec/core/prm/prm_star.h"
#include "rsec/core/revalidation/lazy_querier.h"
#include "rsec/core/revalidation/revalidation.h"
#include "worlds.h"

namespace rsec {
namespace {

const SerialExecutor kSerial;

const Bounds kBounds{{-10, -10, -10}, {10, 10, 10}};

// The roadmap is built in an empty world; the changed scene puts a wall with a window in it.
class Lazy : public ::testing::Test {
 protected:
  Scenario empty = test::boxWorld(kBounds, {});
  Scenario wall = test::boxWorld(kBounds, {{{-0.5, -10, -10}, {0.5, -2, 10}}, {{-0.5, 2, -10}, {0.5, 10, 10}}});
  Roadmap g = [this] {
    PrmSettings st;
    st.vertices = 400;
    return PrmStar(empty, st, kSerial).build();
  }();
};

void expectSamePath(const std::optional<std::vector<State>>& a, const std::optional<std::vector<State>>& b) {
  ASSERT_EQ(a.has_value(), b.has_value());
  if (!a) return;
  ASSERT_EQ(a->size(), b->size());
  for (std::size_t i = 0; i < a->size(); ++i) EXPECT_TRUE(test::sameState((*a)[i], (*b)[i])) << "state " << i;
}

TEST_F(Lazy, AnswersAsThePlannerOnTheRevalidatedRoadmap) {
  LazyQuerier lazy(wall, g);
  const auto revalidated = revalidate(wall, g, kSerial).roadmap;
  const RoadmapQuerier eager(wall, revalidated, kSerial, CertificateMode::Off, lazy.k());
  std::size_t answered = 0, bent = 0;
  for (const Query& q : drawQueries(wall, 40, 3)) {
    const auto a = lazy.planStates(q), b = eager.planStates(q);
    expectSamePath(a, b);
    answered += a.has_value(), bent += a && a->size() > 2;
  }
  EXPECT_GE(answered, 36u);
  EXPECT_GE(bent, 30u);
  // It checked a share of the roadmap, and the wall cost it something.
  const LazyFigures& f = lazy.figures();
  EXPECT_LT(f.edges_checked, g.edgeCount() / 2);
  EXPECT_GT(f.edges_refused + f.vertices_refused, 0u);
  EXPECT_GT(f.searches, answered);
}

TEST_F(Lazy, WhatItLearnsServesTheNextQuery) {
  LazyQuerier lazy(wall, g);
  const Query q = drawQueries(wall, 1, 5)[0];
  ASSERT_TRUE(lazy.planStates(q));
  const LazyFigures first = lazy.figures();
  ASSERT_TRUE(lazy.planStates(q));
  EXPECT_EQ(lazy.figures().edges_checked, first.edges_checked);  // the same path, known valid
  EXPECT_EQ(lazy.figures().searches, first.searches + 1);
}

TEST_F(Lazy, InTheRoadmapsOwnSceneItIsThePlainPlanner) {
  LazyQuerier lazy(empty, g);
  const RoadmapQuerier eager(empty, g, kSerial, CertificateMode::Off);
  EXPECT_EQ(lazy.k(), prmStarK(g.vertexCount()));
  for (const Query& q : drawQueries(empty, 10, 4)) expectSamePath(lazy.planStates(q), eager.planStates(q));
  EXPECT_EQ(lazy.figures().edges_refused + lazy.figures().vertices_refused, 0u);
}

// A scene that closes the window: no path across, found without checking every edge.
TEST_F(Lazy, NoPathWhenTheSceneCutsTheRoadmap) {
  const Scenario closed = test::boxWorld(kBounds, {{{-0.5, -10, -10}, {0.5, 10, 10}}});
  LazyQuerier lazy(closed, g);
  EXPECT_FALSE(lazy.planStates({test::at(-5, 0, 0), test::at(5, 0, 0)}));
  EXPECT_TRUE(lazy.planStates({test::at(-5, 0, 0), test::at(-5, 5, 5)}));
}

}  // namespace
}  // namespace rsec
