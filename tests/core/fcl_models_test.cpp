// The FCL models both collision worlds build: a mesh's BVH, and a Geometry
// of a mesh with FCL's own shapes, in contact and apart.
#include "rsec/core/world/detail/fcl_models.h"

#include <gtest/gtest.h>

#include <random>

#include "fcl_traversals.h"

namespace rsec {
namespace {

fcl::Transform3d shifted(double x) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.translation() = Eigen::Vector3d(x, 0, 0);
  return t;
}

TEST(FclModels, TwoBoxMeshesTouchWhenTheyOverlapAndTheDistanceBoundsFromBelow) {
  detail::BvhModel a, b;
  detail::buildBvh(a, makeBox({-1, -1, -1}, {1, 1, 1}));
  detail::buildBvh(b, makeBox({-1, -1, -1}, {1, 1, 1}));
  EXPECT_TRUE(detail::inContact(a, shifted(0), b, shifted(1.5)));
  EXPECT_FALSE(detail::inContact(a, shifted(0), b, shifted(3)));
  const double d = detail::distanceLowerBound(a, shifted(0), b, shifted(3), 0.0);
  EXPECT_NEAR(d, 1.0, 1e-9);
  EXPECT_LE(detail::distanceLowerBound(a, shifted(0), b, shifted(3), 0.5), 1.0);
}

TEST(FclModels, AGeometryOfShapesIsSolid) {
  const detail::Geometry ball(TriangleMesh{}, {Shape{Shape::Kind::kSphere, {0.5, 0, 0}}});
  const detail::Geometry big(makeBox({-2, -2, -2}, {2, 2, 2}), {});
  EXPECT_FALSE(ball.empty());
  // A mesh is a surface: a ball wholly inside the big box's mesh does not touch it.
  EXPECT_FALSE(detail::inContact(ball, shifted(0), big, shifted(0)));
  const detail::Geometry solid(TriangleMesh{}, {Shape{Shape::Kind::kBox, {4, 4, 4}}});
  EXPECT_TRUE(detail::inContact(ball, shifted(0), solid, shifted(0)));
  EXPECT_NEAR(detail::distanceLowerBound(ball, shifted(3), solid, shifted(0), 0.0), 0.5, 1e-6);
  EXPECT_TRUE(detail::Geometry(TriangleMesh{}, {}).empty());
}

// Anywhere in [-3, 3]^3, any orientation: from overlapping to far apart.
fcl::Transform3d randomPose(std::mt19937& rng) {
  return test::randomPose(rng, Eigen::Vector3d::Constant(-3), Eigen::Vector3d::Constant(3));
}

// rsec's own walks of two BVHs answer as FCL's traversals do, to the bit, on
// meshes deep enough for the descent and pruning rules to matter.
TEST(FclModels, TheMeshWalksAnswerAsFclsOwnTraversals) {
  const TriangleMesh ball = Shape{Shape::Kind::kSphere, {1.2, 0, 0}}.tessellated(),
                     rod = Shape{Shape::Kind::kCylinder, {0.4, 3, 0}}.tessellated();
  detail::BvhModel a, b;
  detail::buildBvh(a, ball);
  detail::buildBvh(b, rod);
  ASSERT_GT(a.getNumBVs(), 63);
  std::mt19937 rng(11);
  std::vector<std::pair<fcl::Transform3d, fcl::Transform3d>> poses;
  for (int i = 0; i < 1500; ++i) poses.emplace_back(randomPose(rng), randomPose(rng));
  const int touching = test::expectFclsAnswers(a, b, poses, {0.25, 1.0});
  EXPECT_GT(touching, 100);
  EXPECT_LT(touching, 1400);
}

// The balls and boxes answer a pair only where FCL would have answered the
// same: contact and distances are those of the bare meshes, to the bit at
// rel_err 0, and the bound never exceeds a distance, shapes included.
TEST(FclModels, TheBoundsAnswerOnlyAsFclWould) {
  const TriangleMesh plank = makeBox({-2, -0.1, -0.3}, {2, 0.1, 0.3}), cube = makeBox({-1, -1, -1}, {1, 1, 1});
  const Shape rod{Shape::Kind::kCylinder, {0.3, 3, 0}, Eigen::Isometry3d(Eigen::Translation3d(0.5, 0, 0))};
  const detail::Geometry a(plank, {}), b(cube, {}), c(TriangleMesh{}, {rod});
  detail::BvhModel bare_a, bare_b, enclosing_c;
  detail::buildBvh(bare_a, plank);
  detail::buildBvh(bare_b, cube);
  detail::buildBvh(enclosing_c, rod.tessellated());
  std::mt19937 rng(7);
  int proved_apart = 0, touching = 0;
  for (int i = 0; i < 2000; ++i) {
    const fcl::Transform3d pa = randomPose(rng), pb = randomPose(rng);
    const bool contact = detail::inContact(bare_a, pa, bare_b, pb);
    ASSERT_EQ(detail::inContact(a, pa, b, pb), contact) << i;
    const double bound = detail::boundsApart(a, pa, b, pb);
    ASSERT_LE(bound, detail::distanceLowerBound(bare_a, pa, bare_b, pb, 0.0) + 1e-9) << i;
    ASSERT_LE(detail::boundsApart(c, pa, b, pb), detail::distanceLowerBound(enclosing_c, pa, bare_b, pb, 0.0) + 1e-9)
        << i;
    for (const double enough : {0.25, 1.0, std::numeric_limits<double>::infinity()}) {
      ASSERT_EQ(detail::distanceLowerBound(a, pa, b, pb, 0.0, enough),
                detail::distanceLowerBound(bare_a, pa, bare_b, pb, 0.0, enough)) << i;
      ASSERT_DOUBLE_EQ(detail::distanceLowerBound(a, pa, b, pb, 0.5, enough),
                       detail::distanceLowerBound(bare_a, pa, bare_b, pb, 0.5, enough)) << i;
    }
    proved_apart += bound > 1e-4;
    touching += contact;
  }
  // Both kinds of pair were met, and the bounds left some apart pairs to FCL.
  EXPECT_GT(proved_apart, 100);
  EXPECT_GT(touching, 100);
  EXPECT_LT(proved_apart + touching, 2000);
}

}  // namespace
}  // namespace rsec
