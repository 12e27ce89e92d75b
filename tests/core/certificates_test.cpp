// Safety certificates: the displacement bound is sound, and certified motion
// validation gives the plain discrete check's answers with fewer checks.
#include <gtest/gtest.h>

#include "rsec/core/contraction/detail/contractibility.h"
#include "rsec/core/motion/local_planner.h"
#include "worlds.h"

namespace rsec {
namespace {

using test::at;

State randomPose(Rng& rng, double extent) {
  State s = SE3Space(Bounds{Eigen::Vector3d::Constant(-extent), Eigen::Vector3d::Constant(extent)}).sampleUniform(rng);
  return s;
}

TEST(DisplacementBound, NoRobotPointMovesFartherThanTheBound) {
  Rng rng(5);
  std::vector<Eigen::Vector3d> robot(64);
  double radius = 0;
  for (auto& x : robot) {
    x = Eigen::Vector3d(uniform01(rng) - 0.5, uniform01(rng) - 0.5, uniform01(rng) - 0.5) * 30.0;
    radius = std::max(radius, x.norm());
  }
  const auto place = [](const State& s, const Eigen::Vector3d& x) { return Eigen::Vector3d(s.q.normalized() * x + s.t); };
  double worst = 0;
  for (int i = 0; i < 4000; ++i) {
    const State a = randomPose(rng, 50);
    State b = randomPose(rng, 50);
    // Below OMPL's angle resolution, interpolation does not rotate at all.
    if (i % 4 == 0) b.q = a.q * Eigen::Quaterniond(Eigen::AngleAxisd(1e-4 * uniform01(rng), Eigen::Vector3d::UnitX()));
    if (i % 4 == 1) b.q = Eigen::Quaterniond(-a.q.coeffs());  // the same rotation, other sign
    const double bound = SE3Space::displacementBound(a, b, radius);
    for (double s : {0.0, 0.13, 0.5, 0.77, 1.0, uniform01(rng)}) {
      const State m = SE3Space::interpolate(a, b, s);
      for (const auto& x : robot) {
        const double from_a = (place(m, x) - place(a, x)).norm(), from_b = (place(m, x) - place(b, x)).norm();
        EXPECT_LE(from_a, s * bound + 1e-9);
        EXPECT_LE(from_b, (1 - s) * bound + SE3Space::rotationLag(a, b, radius) + 1e-9);
        if (s * bound > 1e-3) worst = std::max(worst, from_a / (s * bound));
      }
    }
  }
  EXPECT_LE(worst, 1.0);
  EXPECT_GT(worst, 0.5);  // and it is not loose by much
}

// Pillars in a flat world; motions of every kind between random valid states.
class CertifiedMotions : public ::testing::Test {
 protected:
  Scenario s = test::boxWorld(Bounds{{-10, -10, -10}, {10, 10, 10}},
                              {{{-0.5, -10, -10}, {0.5, -2, 10}}, {{-0.5, 2, -10}, {0.5, 10, 10}}, {{4, -1, -10}, {6, 1, 10}}},
                              0.3);
  std::vector<State> validStates(std::size_t n) {
    const LocalPlanner plain(s.space, *s.world);
    Rng rng(9);
    std::vector<State> out;
    while (out.size() < n) {
      const State x = s.space.sampleUniform(rng);
      if (plain.isValid(x)) out.push_back(x);
    }
    return out;
  }
};

TEST_F(CertifiedMotions, SameAnswersAsThePlainCheckWithFewerChecks) {
  const LocalPlanner plain(s.space, *s.world);
  const LocalPlanner certified(s.space, *s.world, CertificatePolicy{true, 8.0, 8});
  const auto states = validStates(120);
  int valid = 0, invalid = 0;
  for (std::size_t i = 0; i + 1 < states.size(); ++i)
    for (std::size_t j = i + 1; j < states.size(); j += 7) {
      const State &a = states[i], &b = states[j];
      const bool want = plain.motionValid(a, b);
      EXPECT_EQ(certified.motionValid(a, certified.clearance(a), b, certified.clearance(b)), want) << i << " " << j;
      EXPECT_EQ(certified.motionValid(a, b), want);  // ends unknown: middle certificates only
      (want ? valid : invalid)++;
    }
  EXPECT_GT(valid, 50);
  EXPECT_GT(invalid, 50);
  EXPECT_LT(certified.counts().collision * 3, plain.counts().collision);
}

TEST_F(CertifiedMotions, TheCheapClearanceBoundIsWithinItsSlack) {
  for (const State& x : validStates(300)) {
    const double exact = s.world->clearance(x), bound = s.world->clearanceLowerBound(x, kCertificateSlack);
    EXPECT_LE(bound, exact);
    EXPECT_GE(bound, exact / (1 + kCertificateSlack) * (1 - 1e-12));
  }
  const LocalPlanner plain(s.space, *s.world);
  const LocalPlanner certified(s.space, *s.world, CertificatePolicy{true, 3.0, 3, kCertificateSlack});
  const auto states = validStates(60);
  for (std::size_t i = 0; i + 1 < states.size(); ++i) {
    const State &a = states[i], &b = states[i + 1];
    EXPECT_EQ(certified.motionValid(a, certified.clearance(a), b, certified.clearance(b)), plain.motionValid(a, b));
  }
}

// A query asked only up to `enough` (a mid-stretch clearance asks no more than
// its stretch needs) is the clearance up to that bound, within the slack.
TEST_F(CertifiedMotions, AClearanceAskedUpToABoundIsTheClearanceUpToIt) {
  int capped = 0;
  for (const State& x : validStates(200)) {
    const double exact = s.world->clearance(x);
    for (const double enough : {0.02, 0.2, 1.0, 5.0}) {
      const double wanted = std::min(exact, enough);
      capped += exact > enough;
      EXPECT_EQ(s.world->clearanceLowerBound(x, 0.0, enough), wanted);
      const double bound = s.world->clearanceLowerBound(x, kCertificateSlack, enough);
      EXPECT_LE(bound, wanted);
      EXPECT_GE(bound, wanted / (1 + kCertificateSlack) * (1 - 1e-12));
    }
  }
  EXPECT_GT(capped, 100);
}

TEST_F(CertifiedMotions, EndsWithLargeClearancesCertifyAShortMotionOutright) {
  const LocalPlanner certified(s.space, *s.world, CertificatePolicy{true, 8.0, 1000});
  const State a = at(-6, 0, 0), b = at(-6, 0.5, 0);
  const double ca = certified.clearance(a), cb = certified.clearance(b);
  ASSERT_GT(ca + cb, SE3Space::displacementBound(a, b, s.world->robotRadius()));
  EXPECT_TRUE(certified.motionValid(a, ca, b, cb));
  EXPECT_EQ(certified.counts().collision, 0u);
}

TEST_F(CertifiedMotions, DriftPreTestsNeverContradictTheScan) {
  const SerialExecutor serial;
  const LocalPlanner planner(s.space, *s.world);
  Roadmap g;
  Rng rng(4);
  for (int i = 0; i < 40; ++i) g.addVertex(s.space.sampleUniform(rng));
  // Merged vertices with random ancestor sets, placed near their ancestors' centre.
  for (int i = 0; i < 300; ++i) {
    std::vector<VertexId> anc;
    for (VertexId a = 0; a < 40; ++a)
      if (uniform01(rng) < 0.15) anc.push_back(a);
    if (anc.empty()) continue;
    const State x = SE3Space::interpolate(g.originalState(anc.front()), g.originalState(anc.back()), uniform01(rng));
    const VertexId v = g.addVertex(x, anc);
    const double radius = ContractibilityChecker::ancestorRadius(g, g.ancestors(v), x);
    for (double bound : {radius * 0.5, radius, radius * 1.5, 4.0, 12.0}) {
      const ContractibilityChecker checker(planner, serial, bound);
      const State p = SE3Space::interpolate(x, randomPose(rng, 10), uniform01(rng) * 0.3);
      bool scan = true;
      for (VertexId a : g.ancestors(v)) scan = scan && SE3Space::distance(g.originalState(a), p) <= bound;
      CheckStats stats;
      EXPECT_EQ(checker.driftHolds(g, v, radius, p, stats), scan);
    }
  }
}

// The tuner tries each cutoff in turn, then serves the fastest but for one
// motion in 32 that tries the others; a cutoff that turns slow loses its place.
}  // namespace
}  // namespace rsec
