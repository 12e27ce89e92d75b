// The FCL models both collision worlds build: a mesh's BVH, and a Geometry
// of a mesh with FCL's own shapes, in contact and apart.
#include "rsec/core/world/detail/fcl_models.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace rsec
