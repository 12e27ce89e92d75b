// The joint space against OMPL's RealVectorStateSpace and SO2StateSpace.
#include <gtest/gtest.h>

#include <numbers>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include "rsec/core/space/joint_space.h"

namespace rsec {
namespace {

namespace ob = ompl::base;
constexpr double kPi = std::numbers::pi;

TEST(JointSpace, MatchesOmplsRealVectorStateSpace) {
  const std::vector<JointLimits> limits{{-2.9, 2.9}, {-1.76, 1.76}, {-3.07, -0.07}, {0.0, 0.4}, {-0.02, 3.75}};
  const JointSpace space(limits, 0.02);
  auto ompl_space = std::make_shared<ob::RealVectorStateSpace>(limits.size());
  ob::RealVectorBounds bounds(limits.size());
  for (std::size_t i = 0; i < limits.size(); ++i) bounds.setLow(i, limits[i].lower), bounds.setHigh(i, limits[i].upper);
  ompl_space->setBounds(bounds);
  ompl_space->setLongestValidSegmentFraction(0.02);
  ompl_space->setup();
  EXPECT_NEAR(space.diagonal(), ompl_space->getMaximumExtent(), 1e-12);
  ob::ScopedState<ob::RealVectorStateSpace> a(ompl_space), b(ompl_space), mid(ompl_space);
  Rng rng(5);
  for (int n = 0; n < 300; ++n) {
    JointState p = space.sampleUniform(rng), q = space.sampleUniform(rng);
    if (n % 3 == 0) q = space.interpolate(p, q, 0.01);  // short motions too
    ASSERT_TRUE(space.inBounds(p));
    for (int i = 0; i < space.dimension(); ++i) a[i] = p[i], b[i] = q[i];
    EXPECT_NEAR(space.distance(p, q), ompl_space->distance(a.get(), b.get()), 1e-12);
    EXPECT_EQ(space.validSegmentCount(p, q), ompl_space->validSegmentCount(a.get(), b.get()));
    const double t = uniform01(rng);
    ompl_space->interpolate(a.get(), b.get(), t, mid.get());
    const JointState m = space.interpolate(p, q, t);
    for (int i = 0; i < space.dimension(); ++i) EXPECT_NEAR(m[i], mid[i], 1e-12);
  }
}

TEST(JointSpace, AContinuousJointGoesTheShortWayAsOmplsSO2) {
  const JointSpace space({{0, 0, true}});
  auto so2 = std::make_shared<ob::SO2StateSpace>();
  ob::ScopedState<ob::SO2StateSpace> a(so2), b(so2), mid(so2);
  EXPECT_NEAR(space.diagonal(), so2->getMaximumExtent(), 1e-12);
  Rng rng(9);
  for (int n = 0; n < 300; ++n) {
    const JointState p = space.sampleUniform(rng), q = space.sampleUniform(rng);
    a->value = p[0], b->value = q[0];
    EXPECT_NEAR(space.distance(p, q), so2->distance(a.get(), b.get()), 1e-12);
    const double t = uniform01(rng);
    so2->interpolate(a.get(), b.get(), t, mid.get());
    EXPECT_NEAR(space.interpolate(p, q, t)[0], mid->value, 1e-12);
    EXPECT_TRUE(space.inBounds(space.interpolate(p, q, t)));
  }
  // From 3 to -3 is 2 pi - 6 the positive way, across pi.
  EXPECT_NEAR(space.difference(0, 3.0, -3.0), 2 * kPi - 6.0, 1e-12);
}

TEST(JointSpace, WeightsScaleEachJointsShareOfTheDistance) {
  const JointSpace space({{-1, 1, false, 2.0}, {-1, 1, false, 0.5}});
  JointState a(2), b(2);
  a << 0, 0;
  b << 0.3, 0.4;
  EXPECT_NEAR(space.distance(a, b), std::hypot(0.6, 0.2), 1e-12);
  EXPECT_NEAR(space.diagonal(), std::hypot(4.0, 1.0), 1e-12);
}

TEST(JointSpace, RefusesLimitsThatAreNoRange) {
  EXPECT_THROW(JointSpace({{1, 1}}), std::invalid_argument);
  EXPECT_THROW(JointSpace({{0, 1, false, 0.0}}), std::invalid_argument);
  EXPECT_THROW(JointSpace({}), std::invalid_argument);
  const JointSpace space({{-1, 1}});
  EXPECT_FALSE(space.inBounds(JointState::Constant(1, 1.5)));
  EXPECT_FALSE(space.inBounds(JointState::Zero(2)));
}

}  // namespace
}  // namespace rsec
