#pragma once
// A cheap lower bound on how far a placed mesh is from a fixed one, asked
// before FCL: the fixed mesh's distance at the points of a regular grid,
// found a block of points at a time on first use and kept, and the moving
// mesh held in balls. A state whose balls all lie farther from the fixed
// mesh than the grid's own error is apart without a traversal.
#include <Eigen/Geometry>
#include <atomic>
#include <memory>
#include <vector>

#include "rsec/core/world/mesh.h"

namespace rsec::detail {

struct Ball {
  Eigen::Vector3d centre;
  double radius;
};

// Balls that together hold every point of the mesh's triangles (the
// circumscribed balls of the cells, of edge at most `cell`, of its bounding
// box that a triangle's box meets). The mesh must have triangles.
std::vector<Ball> coveringBalls(const TriangleMesh& mesh, double cell);

class DistanceGrid {
 public:
  using Index3 = Eigen::Array<long, 3, 1>;
  // Grid points `spacing` apart over `region`, each holding its distance
  // to the mesh's triangles, or `cap` where that is farther. A block's
  // memory is taken when it is first asked, so a grid finer than the
  // motions visit costs nothing where they do not go.
  DistanceGrid(const TriangleMesh& mesh, const Eigen::AlignedBox3d& region, double spacing, double cap);
  ~DistanceGrid();
  DistanceGrid(const DistanceGrid&) = delete;
  DistanceGrid& operator=(const DistanceGrid&) = delete;
  // At most the distance from p to the mesh's triangles, and at most cap:
  // the nearest grid point's distance less p's distance from it (distance
  // is 1-Lipschitz); -infinity outside the region. Thread-safe: a block's
  // distances are a function of the block, so threads that fill it at once
  // store the same.
  double lowerBound(const Eigen::Vector3d& p) const;

 private:
  static constexpr long kBlock = 8;  // points along a block's edge
  static constexpr long kBlockPoints = kBlock * kBlock * kBlock;
  const float* block(long index, const Index3& first) const;
  std::unique_ptr<float[]> fill(const Index3& first) const;

  std::vector<std::array<Eigen::Vector3d, 3>> triangles_;
  std::vector<Eigen::AlignedBox3d> boxes_;  // each triangle's
  Eigen::Vector3d origin_;
  double spacing_;
  double cap_;
  Index3 blocks_;  // along each axis
  // Null until filled. Threads that fill a block at once compute the same
  // values; the first to publish keeps its copy.
  std::unique_ptr<std::atomic<const float*>[]> block_;
};

}  // namespace rsec::detail
