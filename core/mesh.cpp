#include "mesh.h"

namespace rsec {

Eigen::Vector3d TriangleMesh::vertexMean() const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& v : vertices) sum += v;
  return vertices.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(vertices.size()));
}

void TriangleMesh::translate(const Eigen::Vector3d& offset) {
  for (auto& v : vertices) v += offset;
}

void TriangleMesh::append(const TriangleMesh& other) {
  const auto base = static_cast<std::uint32_t>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (auto tri : other.triangles) triangles.push_back({tri[0] + base, tri[1] + base, tri[2] + base});
}

}  // namespace rsec
