// Primitives as FCL's own shapes: the contact and distance answers against
// a small box, beside the mesh that encloses the shape, and their reach.
#include <gtest/gtest.h>

#include "rsec/core/world/detail/fcl_models.h"
#include "rsec/core/base/random.h"
#include "rsec/core/world/shape.h"

namespace rsec {
namespace {

using detail::Geometry;

std::vector<Shape> everyKind() {
  Eigen::Isometry3d turned = Eigen::Isometry3d::Identity();
  turned.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  turned.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
  return {Shape{Shape::Kind::kBox, {0.4, 0.6, 1.0}, turned}, Shape{Shape::Kind::kSphere, {0.5, 0, 0}, turned},
          Shape{Shape::Kind::kCylinder, {0.3, 1.2, 0}, turned}, Shape{Shape::Kind::kCone, {0.4, 1.0, 0}, turned}};
}

fcl::Transform3d at(const Eigen::Vector3d& p) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.translation() = p;
  return t;
}

// A shape is solid and a mesh is a surface: a probe wholly inside the
// shape touches it but not its mesh.
TEST(Shape, TouchesWhatItsEnclosingMeshTouchesAndNoMore) {
  const Geometry probe(makeBox(Eigen::Vector3d::Constant(-0.05), Eigen::Vector3d::Constant(0.05)), {});
  const Geometry point(makeBox(Eigen::Vector3d::Constant(-1e-4), Eigen::Vector3d::Constant(1e-4)), {});
  const fcl::Transform3d origin = fcl::Transform3d::Identity();
  Rng rng(3);
  for (const Shape& shape : everyKind()) {
    const Geometry exact(TriangleMesh{}, {shape}), enclosing(shape.tessellated(), {});
    int agree = 0, touching = 0, inside = 0;
    constexpr int kProbes = 400;
    for (int n = 0; n < kProbes; ++n) {
      const Eigen::Vector3d p = shape.pose.translation() +
                                Eigen::Vector3d(uniform01(rng), uniform01(rng), uniform01(rng)) * 1.6 -
                                Eigen::Vector3d::Constant(0.8);
      const bool hit = inContact(exact, origin, probe, at(p)), mesh_hit = inContact(enclosing, origin, probe, at(p));
      const double d = distanceLowerBound(exact, origin, probe, at(p), 0.0);
      const double mesh_d = distanceLowerBound(enclosing, origin, probe, at(p), 0.0);
      const std::string where = "kind " + std::to_string(static_cast<int>(shape.kind));
      EXPECT_EQ(hit, d == 0.0) << where << ": distance " << d;
      if (hit && !mesh_hit) {
        EXPECT_TRUE(inContact(exact, origin, point, at(p))) << where << ": touches the shape but not its mesh, outside";
        ++inside;
        continue;
      }
      if (!mesh_hit) {
        EXPECT_GE(d + 1e-6, mesh_d) << where;  // the mesh encloses the shape
      }
      agree += hit == mesh_hit;
      touching += hit;
    }
    EXPECT_GT(agree, (kProbes - inside) * 9 / 10) << "kind " << static_cast<int>(shape.kind);  // apart from near the surface
    EXPECT_GT(touching, kProbes / 40) << "kind " << static_cast<int>(shape.kind);
  }
}

TEST(Shape, ASphereIsExactWhereItsTessellationIsNot) {
  const Geometry sphere(TriangleMesh{}, {Shape{Shape::Kind::kSphere, {0.5, 0, 0}}});
  const Geometry wall(makeBox({0, -1, -1}, {1, 1, 1}), {});
  // A wall 1 mm beyond the surface on a diagonal, where a prism about the sphere would reach it.
  const Eigen::Vector3d diagonal = Eigen::Vector3d(1, 1, 0).normalized();
  const auto wall_at = [&](double gap) {
    fcl::Transform3d t = fcl::Transform3d::Identity();
    t.linear() = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    t.translation() = diagonal * (0.5 + gap);
    return t;
  };
  EXPECT_FALSE(inContact(sphere, fcl::Transform3d::Identity(), wall, wall_at(0.001)));
  EXPECT_NEAR(distanceLowerBound(sphere, fcl::Transform3d::Identity(), wall, wall_at(0.001), 0.0), 0.001, 1e-6);
  EXPECT_TRUE(inContact(sphere, fcl::Transform3d::Identity(), wall, wall_at(-0.001)));
  const Geometry prism(Shape{Shape::Kind::kSphere, {0.5, 0, 0}}.tessellated(), {});
  EXPECT_TRUE(inContact(prism, fcl::Transform3d::Identity(), wall, wall_at(0.001)));
}

TEST(Shape, ReachBoundsEveryPointOfItsTessellation) {
  for (const Shape& shape : everyKind()) {
    double farthest = 0;
    for (const auto& v : shape.tessellated().vertices) farthest = std::max(farthest, v.norm());
    // The tessellation encloses the shape, so it may reach a little farther.
    EXPECT_GE(shape.reach() * 1.05, farthest) << "kind " << static_cast<int>(shape.kind);
    EXPECT_LE(shape.reach(), shape.pose.translation().norm() + shape.size.norm());
  }
}

}  // namespace
}  // namespace rsec
