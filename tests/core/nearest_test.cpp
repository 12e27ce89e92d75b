// Nearest neighbours by exact scan: against a brute-force sort, ties by
// index, the skipped point, the radius form.
#include "rsec/core/graph/nearest.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "rsec/core/base/random.h"
#include "rsec/core/space/se3_space.h"

namespace rsec {
namespace {

std::vector<State> randomStates(std::size_t n, std::uint64_t seed) {
  const SE3Space space(Bounds{{-5, -5, -5}, {5, 5, 5}});
  Rng rng(seed);
  std::vector<State> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(space.sampleUniform(rng));
  return out;
}

std::vector<NeighborCandidate> bruteForce(std::span<const State> points, const State& q, std::size_t skip) {
  std::vector<NeighborCandidate> all;
  for (std::uint32_t i = 0; i < points.size(); ++i)
    if (i != skip) all.push_back({SE3Metric::distance(points[i], q), i});
  std::sort(all.begin(), all.end());
  return all;
}

TEST(Nearest, KNearestIsTheBruteForceSortsHead) {
  const auto points = randomStates(400, 3);
  const SE3Metric metric;
  for (std::uint32_t q : {0u, 17u, 399u}) {
    const auto got = kNearest(metric, std::span<const State>(points), points[q], 12, q);
    auto want = bruteForce(points, points[q], q);
    want.resize(12);
    EXPECT_EQ(got, want) << q;
  }
  EXPECT_EQ(kNearest(metric, std::span<const State>(points), points[0], 1000).size(), points.size());
}

TEST(Nearest, WithinRadiusIsEveryPointInsideAndNoOther) {
  const auto points = randomStates(300, 4);
  const SE3Metric metric;
  const double r = 3.0;
  const auto got = withinRadius(metric, std::span<const State>(points), points[5], r, 5u);
  auto want = bruteForce(points, points[5], 5);
  want.erase(std::find_if(want.begin(), want.end(), [&](const auto& c) { return c.distance > r; }), want.end());
  EXPECT_EQ(got, want);
  EXPECT_FALSE(got.empty());
}

TEST(Nearest, TiesAreBrokenByIndex) {
  std::vector<State> points(4);  // all at the origin
  const auto got = kNearest(SE3Metric{}, std::span<const State>(points), State{}, 3);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].index, 0u);
  EXPECT_EQ(got[1].index, 1u);
  EXPECT_EQ(got[2].index, 2u);
}

}  // namespace
}  // namespace rsec
