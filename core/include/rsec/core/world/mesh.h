#pragma once
// A triangle soup: what collision checking needs of a robot or an obstacle.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace rsec {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  Eigen::Vector3d vertexMean() const;
  void translate(const Eigen::Vector3d& offset);
  void append(const TriangleMesh& other);
};

// An axis-aligned box [lo, hi] as 12 triangles, outward-facing.
TriangleMesh makeBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

}  // namespace rsec
