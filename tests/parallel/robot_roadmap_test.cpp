// A robot's roadmap in its joint space, end to end on the Panda before its
// shelf (data/scenarios/panda_shelf.cfg): PRM* and RSEC give the same
// roadmap at any thread count, and what they keep holds — valid motions for
// edges, every original state within the drift bound of its vertex, certified
// motions answered as plain ones, queries answered on the sparse roadmap.
#include <gtest/gtest.h>

#include <memory>

#include "roadmaps.h"
#include "threads.h"
#include "rsec/core/evaluation/evaluation.h"
#include "rsec/core/ompl/ompl_prm_star.h"
#include "rsec/core/prm/prm_star.h"
#include "rsec/core/contraction/rsec.h"
#include "rsec/core/spanner/spanner.h"
#include "rsec/io/scenario_file.h"
#include "rsec/parallel/tbb_executor.h"

namespace rsec {
namespace {

const SerialExecutor kSerial;
const TbbExecutor kTbb;
constexpr double kDrift = 0.16;

using test::expectIdentical;
using test::withThreads;

class ParallelRobot : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = std::make_unique<RobotScenario>(loadRobotScenario("panda_shelf"));
    original_ = std::make_unique<JointRoadmap>(prm(kSerial));
  }
  static void TearDownTestSuite() { scenario_.reset(), original_.reset(); }
  static const RobotScenario& scenario() { return *scenario_; }
  static const JointRoadmap& original() { return *original_; }

  static JointRoadmap prm(const Executor& ex) {
    PrmSettings st;
    st.vertices = 120;
    return JointPrmStar(scenario(), st, ex).build();
  }
  static JointRoadmap sparsify(const Executor& ex) {
    RsecSettings st;
    st.drift = kDrift;
    return JointRsec(scenario(), st, ex).run(original());
  }

  static inline std::unique_ptr<RobotScenario> scenario_;
  static inline std::unique_ptr<JointRoadmap> original_;
};

TEST_F(ParallelRobot, PrmStarIsTheSameAtAnyThreadCount) {
  EXPECT_GT(original().edgeCount(), 300u);
  for (int threads : {1, 2}) {
    SCOPED_TRACE(threads);
    expectIdentical(original(), withThreads(threads, [] { return prm(kTbb); }));
  }
}

TEST_F(ParallelRobot, RsecIsTheSameAtAnyThreadCount) {
  const JointRoadmap serial = sparsify(kSerial);
  EXPECT_LT(serial.vertexCount(), original().vertexCount() * 4 / 5);
  expectIdentical(serial, withThreads(2, [] { return sparsify(kTbb); }));
}

// Each edge, checked again by a plain planner (no certificates): a valid
// motion, weighed by the joint space's distance.
void expectValidEdges(const RobotScenario& s, const JointRoadmap& g) {
  const JointLocalPlanner plain(s.space, *s.world);
  g.forEachEdge([&](VertexId u, VertexId v, double w) {
    EXPECT_TRUE(plain.motionValid(g.state(u), g.state(v))) << u << " " << v;
    EXPECT_TRUE(weightAgrees(w, s.space.distance(g.state(u), g.state(v))));
  });
}

TEST_F(ParallelRobot, EveryEdgeOfBothRoadmapsIsAValidMotion) {
  for (VertexId v : original().vertexIds()) EXPECT_TRUE(scenario().world->isValid(original().state(v)));
  expectValidEdges(scenario(), original());
  expectValidEdges(scenario(), sparsify(kTbb));
}

// OMPL's own PRMstar in the robot's joint space (a RealVectorStateSpace of
// its limits): the seed fixes the roadmap, and every edge is a valid motion to us.
TEST_F(ParallelRobot, OmplsPrmStarInJointSpaceIsFixedByItsSeedAndValid) {
  OmplPrmStarSettings st;
  st.vertices = 120;
  st.growth_checks = 5000, st.expansion_checks = 2000;  // phases short enough to take turns below 120 vertices
  OmplPrmStarStats stats;
  const JointRoadmap a = omplPrmStarRoadmap(scenario(), st, &stats);
  EXPECT_GE(a.vertexCount(), 120u);
  EXPECT_GT(stats.expanded_vertices, 0u);
  expectIdentical(a, omplPrmStarRoadmap(scenario(), st));
  expectValidEdges(scenario(), a);
  st.seed = 2;
  EXPECT_NE(test::structureDigest(a), test::structureDigest(omplPrmStarRoadmap(scenario(), st)));
}

TEST_F(ParallelRobot, EveryOriginalStateStaysWithinTheDriftBound) {
  const JointRoadmap sparse = sparsify(kTbb);
  const double bound = kDrift * scenario().diagonal() * (1 + 1e-9);
  std::size_t ancestors = 0;
  for (VertexId v : sparse.vertexIds())
    for (VertexId a : sparse.ancestors(v)) {
      ++ancestors;
      EXPECT_LE(scenario().space.distance(sparse.originalState(a), sparse.state(v)), bound);
    }
  EXPECT_EQ(ancestors, original().vertexCount());
}

TEST_F(ParallelRobot, CertifiedMotionsAnswerAsPlainOnes) {
  const JointLocalPlanner plain(scenario().space, *scenario().world);
  const JointLocalPlanner certified(scenario().space, *scenario().world, CertificatePolicy{true, 100.0, 4, 0.5});
  const auto ids = original().vertexIds();
  std::size_t valid = 0, invalid = 0;
  for (std::size_t i = 0; i + 7 < ids.size(); i += 3) {
    const JointState& a = original().state(ids[i]);
    const JointState& b = original().state(ids[i + 7]);
    const bool answer = plain.motionValid(a, b);
    EXPECT_EQ(certified.motionValid(a, certified.clearance(a), b, certified.clearance(b)), answer) << i;
    (answer ? valid : invalid)++;
  }
  EXPECT_GT(valid, 0u);
  EXPECT_GT(invalid, 0u);
  EXPECT_LT(certified.counts().collision, plain.counts().collision);
}

// The Panda's wrist links stay 2 cm apart while a segment moves a link 20 cm:
// a clearance would certify no state, so auto leaves certificates off (on
// where asked); on a rigid body a clearance covers several segments, and
// auto then goes by the measured cost alone (a timing: the distance grid
// makes bugtrap's checks cheap enough that it may fall either side).
TEST_F(ParallelRobot, AutoCertificatesNeedAClearanceThatCoversASegment) {
  const CertificatePolicy arm = calibrateCertificates(scenario(), CertificateMode::Auto);
  EXPECT_LT(arm.coverage, 0.2);
  EXPECT_FALSE(arm.enabled);
  EXPECT_TRUE(calibrateCertificates(scenario(), CertificateMode::On).enabled);
  const CertificatePolicy body = calibrateCertificates(loadScenario("bugtrap"), CertificateMode::Auto);
  EXPECT_GT(body.coverage, kAutoMinCoverage);
  EXPECT_EQ(body.enabled, body.cost_ratio <= kAutoMaxCostRatio);
}

TEST_F(ParallelRobot, TheSparseRoadmapAnswersQueriesAsTheOriginalDoes) {
  const JointRoadmap sparse = sparsify(kTbb);
  const auto queries = drawQueries(scenario(), 20, 1);
  const auto samples = drawConnectivitySamples(scenario(), 20, 1);
  const auto before = evaluateRoadmap(scenario(), original(), queries, samples, kTbb);
  const auto after = evaluateRoadmap(scenario(), sparse, queries, samples, kTbb);
  const Comparison c = compare(before, after);
  EXPECT_GT(before.answered_share, 0.5);
  EXPECT_GE(after.answered_share, before.answered_share - 0.1);
  EXPECT_GT(c.compression, 1.3);
  EXPECT_GE(c.path_degradation, 0.9);
  EXPECT_LT(c.path_degradation, 1.5);
}

TEST_F(ParallelRobot, SpannerKeepsEveryVertexAndFewerEdges) {
  const JointRoadmap spanner = baswanaSenSpanner(original(), SpannerSettings{});
  EXPECT_EQ(spanner.vertexCount(), original().vertexCount());
  EXPECT_LT(spanner.edgeCount(), original().edgeCount());
  expectValidEdges(scenario(), spanner);
}

}  // namespace
}  // namespace rsec
