// The distance grid and the balls before FCL: the grid never claims more
// distance than there is, and errs by at most its diagonal; the balls
// hold every point of every triangle.
#include "rsec/core/world/detail/distance_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "rsec/core/world/shape.h"

namespace rsec {
namespace {

// The distance from p to the surface of the box [lo, hi]: outside, to the
// box; inside, to its nearest face.
double distanceToBoxSurface(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const Eigen::AlignedBox3d box(lo, hi);
  if (!box.contains(p)) return box.exteriorDistance(p);
  return std::min((p - lo).minCoeff(), (hi - p).minCoeff());
}

Eigen::Vector3d uniformIn(std::mt19937& rng, const Eigen::AlignedBox3d& box) {
  Eigen::Vector3d p;
  for (int k = 0; k < 3; ++k) p[k] = std::uniform_real_distribution<double>(box.min()[k], box.max()[k])(rng);
  return p;
}

TEST(DistanceGrid, NeverAboveTheDistanceAndWithinItsSpacingOfIt) {
  const Eigen::Vector3d lo(-1, -2, -0.5), hi(3, 1, 0.5);
  const Eigen::AlignedBox3d region(Eigen::Vector3d(-4, -5, -3), Eigen::Vector3d(6, 4, 3));
  const double spacing = 0.37, cap = 1.5;
  const detail::DistanceGrid grid(makeBox(lo, hi), region, spacing, cap);
  std::mt19937 rng(3);
  int near = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d p = uniformIn(rng, region);
    const double exact = distanceToBoxSurface(p, lo, hi), bound = grid.lowerBound(p);
    EXPECT_LE(bound, std::min(exact, cap) + 1e-12) << p.transpose();
    // the nearest point lies within half a diagonal, and the distance is
    // 1-Lipschitz: twice that at most
    EXPECT_GE(bound, std::min(exact, cap) - spacing * std::sqrt(3.0) - 1e-6) << p.transpose();
    near += exact < spacing;
  }
  EXPECT_GT(near, 200);  // the points near the surface, where the bound is tightest, were asked
}

// A triangle without area (its corners on a line) is its longest edge.
TEST(DistanceGrid, ATriangleWithoutAreaIsItsEdges) {
  TriangleMesh flat;
  flat.vertices = {{-1, 0, 0}, {2, 0, 0}, {0.5, 0, 0}};
  flat.triangles = {{0, 1, 2}};
  const double spacing = 0.1;
  const detail::DistanceGrid grid(flat, Eigen::AlignedBox3d(Eigen::Vector3d(-3, -2, -2), Eigen::Vector3d(4, 2, 2)),
                                  spacing, 5);
  std::mt19937 rng(4);
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector3d p =
        uniformIn(rng, Eigen::AlignedBox3d(Eigen::Vector3d(-3, -2, -2), Eigen::Vector3d(4, 2, 2)));
    const double exact = (p - Eigen::Vector3d(std::clamp(p.x(), -1.0, 2.0), 0, 0)).norm();
    EXPECT_LE(grid.lowerBound(p), exact + 1e-12) << p.transpose();
    EXPECT_GE(grid.lowerBound(p), exact - spacing * std::sqrt(3.0) - 1e-6) << p.transpose();
  }
}

TEST(DistanceGrid, KnowsNothingOutsideItsRegion) {
  const detail::DistanceGrid grid(makeBox({0, 0, 0}, {1, 1, 1}),
                                  Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(2, 2, 2)), 0.25, 1);
  EXPECT_EQ(grid.lowerBound({5, 0, 0}), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(grid.lowerBound({0.5, -3, 0.5}), -std::numeric_limits<double>::infinity());
  EXPECT_GT(grid.lowerBound({0.5, 0.5, 0.5}), 0.0);  // inside the box, half a side from every face
}

TEST(CoveringBalls, HoldEveryPointOfEveryTriangle) {
  TriangleMesh mesh = Shape{Shape::Kind::kCylinder, {0.4, 2.0, 0}}.tessellated();
  mesh.append(makeBox({-1, 0.2, -0.3}, {0.5, 0.9, 1.7}));
  const double cell = 0.3;
  const auto balls = detail::coveringBalls(mesh, cell);
  ASSERT_FALSE(balls.empty());
  for (const auto& b : balls) EXPECT_LE(b.radius, cell * std::sqrt(3.0) / 2 * (1 + 1e-6));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u;
  for (const auto& t : mesh.triangles)
    for (int i = 0; i < 40; ++i) {
      double a = u(rng), b = u(rng);
      if (a + b > 1) a = 1 - a, b = 1 - b;
      const Eigen::Vector3d p = mesh.vertices[t[0]] + a * (mesh.vertices[t[1]] - mesh.vertices[t[0]]) +
                                b * (mesh.vertices[t[2]] - mesh.vertices[t[0]]);
      double least = std::numeric_limits<double>::infinity();
      for (const auto& ball : balls) least = std::min(least, (p - ball.centre).norm() - ball.radius);
      EXPECT_LE(least, 0.0) << p.transpose();
    }
}

}  // namespace
}  // namespace rsec
