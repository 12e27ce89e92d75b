// Triangle meshes as the worlds are made of: boxes, appending, moving.
#include "rsec/core/world/mesh.h"

#include <gtest/gtest.h>

namespace rsec {
namespace {

TEST(TriangleMesh, ABoxHasTwelveTrianglesOnItsEightCorners) {
  const TriangleMesh box = makeBox({0, 0, 0}, {2, 4, 6});
  EXPECT_EQ(box.triangles.size(), 12u);
  EXPECT_EQ(box.vertices.size(), 8u);
  EXPECT_TRUE(box.vertexMean().isApprox(Eigen::Vector3d(1, 2, 3)));
  for (const auto& t : box.triangles)
    for (int i = 0; i < 3; ++i) EXPECT_LT(static_cast<std::size_t>(t[i]), box.vertices.size());
}

TEST(TriangleMesh, AppendKeepsEachPartsTrianglesOnItsOwnVertices) {
  TriangleMesh a = makeBox({0, 0, 0}, {1, 1, 1});
  const TriangleMesh b = makeBox({5, 5, 5}, {6, 6, 6});
  a.append(b);
  ASSERT_EQ(a.triangles.size(), 24u);
  ASSERT_EQ(a.vertices.size(), 16u);
  for (std::size_t i = 12; i < 24; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_GE(a.vertices[a.triangles[i][k]].x(), 5.0);
  a.translate({1, 0, 0});
  EXPECT_TRUE(a.vertexMean().isApprox(Eigen::Vector3d(4, 3, 3)));
}

}  // namespace
}  // namespace rsec
