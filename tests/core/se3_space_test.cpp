// SE(3) semantics against OMPL's own SE3StateSpace.
#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "rsec/core/ompl/ompl_bridge.h"
#include "rsec/core/space/se3_space.h"

namespace rsec {
namespace {

namespace ob = ompl::base;

class Se3VsOmpl : public ::testing::Test {
 protected:
  Bounds bounds{{-50, -20, -10}, {150, 80, 30}};
  SE3Space space{bounds};
  std::shared_ptr<ob::SE3StateSpace> ompl_space = ompl_bridge::omplSpace(bounds);
};

TEST_F(Se3VsOmpl, DistanceInterpolationAndSegmentCountsMatch) {
  Rng rng(7);
  ob::ScopedState<ob::SE3StateSpace> a(ompl_space), b(ompl_space), mid(ompl_space);
  for (int i = 0; i < 500; ++i) {
    State s1 = space.sampleUniform(rng), s2 = space.sampleUniform(rng);
    if (i % 3 == 0) s2.t = s1.t + Eigen::Vector3d(0.5, 0, 0);  // rotation-dominated pairs too
    ompl_bridge::toOmpl(s1, a.get());
    ompl_bridge::toOmpl(s2, b.get());
    EXPECT_NEAR(SE3Space::distance(s1, s2), ompl_space->distance(a.get(), b.get()), 1e-9);
    EXPECT_EQ(space.validSegmentCount(s1, s2), ompl_space->validSegmentCount(a.get(), b.get()));
    const double t = uniform01(rng);
    const State m = SE3Space::interpolate(s1, s2, t);
    ompl_space->interpolate(a.get(), b.get(), t, mid.get());
    EXPECT_NEAR(m.t.x(), mid->getX(), 1e-9);
    EXPECT_NEAR(m.t.z(), mid->getZ(), 1e-9);
    const auto& r = mid->rotation();
    EXPECT_NEAR(m.q.x(), r.x, 1e-9);
    EXPECT_NEAR(m.q.w(), r.w, 1e-9);
  }
}

TEST(Se3Space, QuaternionSignDoesNotMatter) {
  State a, b;
  b.q.coeffs() = -a.q.coeffs();
  EXPECT_DOUBLE_EQ(SE3Space::distance(a, b), 0.0);
}

TEST(Se3Space, RotationDominatesShortMotions) {
  const SE3Space space(Bounds{{0, 0, 0}, {100, 100, 100}});
  State a, b;
  b.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ()));
  // 0.8 rad of rotation is an SO(3) distance of 0.4: ceil(0.4 / (0.01 * pi/2)) = 26 segments.
  EXPECT_EQ(space.validSegmentCount(a, b), 26u);
}

TEST(Se3Space, SamplesStayInBoundsAndAreUnitQuaternions) {
  const SE3Space space(Bounds{{-1, -2, -3}, {1, 2, 3}});
  Rng rng(3);
  for (int i = 0; i < 1000; ++i) {
    const State s = space.sampleUniform(rng);
    EXPECT_TRUE(space.inBounds(s));
    EXPECT_NEAR(s.q.norm(), 1.0, 1e-12);
  }
}

TEST(Se3Space, RejectsEmptyBounds) {
  EXPECT_THROW(SE3Space(Bounds{{0, 0, 0}, {1, 0, 1}}), std::invalid_argument);
}

}  // namespace
}  // namespace rsec
