#include "rsec/core/world/shape.h"

#include <cmath>
#include <numbers>

namespace rsec {
namespace {

constexpr int kSides = 24;

// A pyramid (top_radius 0) or prism of kSides around the cone or cylinder:
// its faces touch the round surface, so it encloses the shape.
TriangleMesh roundMesh(double radius, double top_radius, double length) {
  const double grow = 1.0 / std::cos(std::numbers::pi / kSides);
  TriangleMesh m;
  for (int i = 0; i < kSides; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kSides;
    m.vertices.emplace_back(grow * radius * std::cos(a), grow * radius * std::sin(a), -length / 2);
    m.vertices.emplace_back(grow * top_radius * std::cos(a), grow * top_radius * std::sin(a), length / 2);
  }
  const auto v = [](int i, int top) { return static_cast<std::uint32_t>(2 * (i % kSides) + top); };
  const auto bottom_centre = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.emplace_back(0, 0, -length / 2);
  m.vertices.emplace_back(0, 0, length / 2);
  for (int i = 0; i < kSides; ++i) {
    m.triangles.push_back({v(i, 0), v(i + 1, 0), v(i + 1, 1)});
    m.triangles.push_back({v(i, 0), v(i + 1, 1), v(i, 1)});
    m.triangles.push_back({bottom_centre, v(i + 1, 0), v(i, 0)});
    m.triangles.push_back({bottom_centre + 1, v(i, 1), v(i + 1, 1)});
  }
  return m;
}

// A latitude-longitude sphere of kSides slices and kSides / 2 stacks, its
// vertices pushed out so far that every face stays outside the sphere (the
// angular radius of a cell is below pi / 12).
TriangleMesh sphereMesh(double r) {
  constexpr int kStacks = kSides / 2;
  const double grow = r / std::cos(std::numbers::pi / 12);
  TriangleMesh m;
  for (int i = 0; i <= kStacks; ++i) {
    const double polar = std::numbers::pi * i / kStacks;
    for (int k = 0; k < kSides; ++k) {
      const double a = 2.0 * std::numbers::pi * k / kSides;
      m.vertices.emplace_back(grow * std::sin(polar) * std::cos(a), grow * std::sin(polar) * std::sin(a),
                              grow * std::cos(polar));
    }
  }
  const auto v = [](int i, int k) { return static_cast<std::uint32_t>(i * kSides + k % kSides); };
  for (int i = 0; i < kStacks; ++i)
    for (int k = 0; k < kSides; ++k) {
      m.triangles.push_back({v(i, k), v(i + 1, k), v(i + 1, k + 1)});
      m.triangles.push_back({v(i, k), v(i + 1, k + 1), v(i, k + 1)});
    }
  return m;
}

}  // namespace

double Shape::reach() const {
  const double centre = pose.translation().norm();
  switch (kind) {
    case Kind::kBox: return centre + size.norm() / 2;
    case Kind::kSphere: return centre + size.x();
    case Kind::kCylinder:
    case Kind::kCone: return centre + std::hypot(size.x(), size.y() / 2);
  }
  return centre;
}

TriangleMesh Shape::tessellated() const {
  TriangleMesh m;
  switch (kind) {
    case Kind::kBox: m = makeBox(-size / 2, size / 2); break;
    case Kind::kSphere: m = sphereMesh(size.x()); break;
    case Kind::kCylinder: m = roundMesh(size.x(), size.x(), size.y()); break;
    case Kind::kCone: m = roundMesh(size.x(), 0.0, size.y()); break;
  }
  for (auto& p : m.vertices) p = pose * p;
  return m;
}

}  // namespace rsec
