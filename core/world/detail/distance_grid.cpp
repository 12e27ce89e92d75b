#include "rsec/core/world/detail/distance_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rsec::detail {

namespace {

double squaredToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length = ab.squaredNorm();
  const double t = length > 0 ? std::clamp((p - a).dot(ab) / length, 0.0, 1.0) : 0.0;
  return (p - a - t * ab).squaredNorm();
}

// Ericson's closest point on a triangle (Real-Time Collision Detection,
// 5.1.5), as a squared distance. Its regions assume an area: a triangle
// without one is its three edges.
double squaredDistance(const Eigen::Vector3d& p, const std::array<Eigen::Vector3d, 3>& t) {
  const auto& [a, b, c] = t;
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a, bp = p - b, cp = p - c;
  if (!(ab.cross(ac).squaredNorm() > 1e-20 * ab.squaredNorm() * ac.squaredNorm()))
    return std::min({squaredToSegment(p, a, b), squaredToSegment(p, b, c), squaredToSegment(p, c, a)});
  const double d1 = ab.dot(ap), d2 = ac.dot(ap), d3 = ab.dot(bp), d4 = ac.dot(bp), d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d1 <= 0 && d2 <= 0) return ap.squaredNorm();
  if (d3 >= 0 && d4 <= d3) return bp.squaredNorm();
  if (d6 >= 0 && d5 <= d6) return cp.squaredNorm();
  const double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (ap - d1 / (d1 - d3) * ab).squaredNorm();
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (ap - d2 / (d2 - d6) * ac).squaredNorm();
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return (bp - (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b)).squaredNorm();
  const double area = va + vb + vc;
  return (ap - ab * (vb / area) - ac * (vc / area)).squaredNorm();
}

}  // namespace

std::vector<Ball> coveringBalls(const TriangleMesh& mesh, double cell) {
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh.vertices) box.extend(v);
  const Eigen::Array3d extent = box.sizes().array();
  const Eigen::Array3i count = (extent / cell).ceil().max(1.0).cast<int>();
  const Eigen::Array3d edge = extent / count.cast<double>();
  const auto cellOf = [&](const Eigen::Vector3d& p) {
    const Eigen::Array3d safe = edge.max(std::numeric_limits<double>::min());
    return ((p - box.min()).array() / safe).floor().cast<int>().max(0).min(count - 1).eval();
  };
  std::vector<char> met(count.prod(), 0);
  for (const auto& t : mesh.triangles) {
    Eigen::AlignedBox3d tb;
    for (const auto i : t) tb.extend(mesh.vertices[i]);
    const Eigen::Array3i lo = cellOf(tb.min()), hi = cellOf(tb.max());
    for (int x = lo.x(); x <= hi.x(); ++x)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int z = lo.z(); z <= hi.z(); ++z) met[(x * count.y() + y) * count.z() + z] = 1;
  }
  // A cell's points lie within half its diagonal of its centre; the margin
  // covers the rounding of the centre.
  const double radius = 0.5 * edge.matrix().norm() * (1 + 1e-9) + 1e-9 * box.diagonal().norm();
  std::vector<Ball> balls;
  for (int x = 0; x < count.x(); ++x)
    for (int y = 0; y < count.y(); ++y)
      for (int z = 0; z < count.z(); ++z)
        if (met[(x * count.y() + y) * count.z() + z])
          balls.push_back({box.min() + (Eigen::Array3d(x + 0.5, y + 0.5, z + 0.5) * edge).matrix(), radius});
  return balls;
}

DistanceGrid::DistanceGrid(const TriangleMesh& mesh, const Eigen::AlignedBox3d& region, double spacing, double cap)
    : origin_(region.min()),
      spacing_(spacing),
      cap_(cap),
      blocks_((region.sizes().array() / (spacing * kBlock)).floor().cast<long>() + 1),
      block_(std::make_unique<std::atomic<const float*>[]>(blocks_.prod())) {
  for (const auto& t : mesh.triangles) {
    triangles_.push_back({mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]});
    boxes_.emplace_back(mesh.vertices[t[0]]);
    boxes_.back().extend(mesh.vertices[t[1]]).extend(mesh.vertices[t[2]]);
  }
  for (long i = 0; i < blocks_.prod(); ++i) block_[i].store(nullptr, std::memory_order_relaxed);
}

DistanceGrid::~DistanceGrid() {
  for (long i = 0; i < blocks_.prod(); ++i) delete[] block_[i].load(std::memory_order_relaxed);
}

double DistanceGrid::lowerBound(const Eigen::Vector3d& p) const {
  const Eigen::Array3d at = ((p - origin_).array() / spacing_).round();
  // Compared before the cast, so a far or NaN point is outside too.
  if (!((at >= 0).all() && (at < (blocks_ * kBlock).cast<double>()).all()))
    return -std::numeric_limits<double>::infinity();
  const Index3 i = at.cast<long>(), b = i / kBlock;
  const Index3 in = i - b * kBlock;
  const float d = block((b.x() * blocks_.y() + b.y()) * blocks_.z() + b.z(),
                        b * kBlock)[(in.x() * kBlock + in.y()) * kBlock + in.z()];
  return d - (p - (origin_ + (i.cast<double>() * spacing_).matrix())).norm();
}

const float* DistanceGrid::block(long index, const Index3& first) const {
  const float* kept = block_[index].load(std::memory_order_acquire);
  if (kept) return kept;
  auto filled = fill(first);
  if (block_[index].compare_exchange_strong(kept, filled.get(), std::memory_order_acq_rel)) return filled.release();
  return kept;  // another thread published the same values first
}

// Each point's distance to the triangles within cap of the block, kept as
// the float just below it, less a margin for the rounding of the point.
std::unique_ptr<float[]> DistanceGrid::fill(const Index3& first) const {
  const Eigen::Vector3d lo = origin_ + (first.cast<double>() * spacing_).matrix();
  const Eigen::AlignedBox3d block(lo, lo.array() + (kBlock - 1) * spacing_);
  // A triangle can be a point's nearest only if its box comes within the
  // least, over the triangles, of their farthest distance from the block
  // (at a corner: distance to a triangle is convex). Those left give each
  // point the same least distance as all would.
  double farthest = cap_ * cap_;
  std::vector<std::size_t> candidates;  // a pass over all: O(triangles) a block
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    if (!(boxes_[t].squaredExteriorDistance(block) <= farthest)) continue;
    candidates.push_back(t);
    double corners = 0;
    for (int c = 0; c < 8; ++c)
      corners = std::max(corners,
                         squaredDistance(block.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)), triangles_[t]));
    farthest = std::min(farthest, corners);
  }
  std::vector<const std::array<Eigen::Vector3d, 3>*> near;
  for (const std::size_t t : candidates)
    if (boxes_[t].squaredExteriorDistance(block) <= farthest) near.push_back(&triangles_[t]);
  const double slack = 1e-12 * (lo.cwiseAbs().maxCoeff() + kBlock * spacing_ + cap_);
  auto distance = std::make_unique<float[]>(kBlockPoints);
  for (long x = 0; x < kBlock; ++x)
    for (long y = 0; y < kBlock; ++y)
      for (long z = 0; z < kBlock; ++z) {
        const Eigen::Vector3d p = lo + (Eigen::Array3d(x, y, z) * spacing_).matrix();
        double squared = cap_ * cap_;
        for (const auto* t : near) squared = std::min(squared, squaredDistance(p, *t));
        const double d = std::max(0.0, std::sqrt(squared) - slack);
        float kept = static_cast<float>(d);
        if (kept > d) kept = std::nextafter(kept, 0.0f);
        distance[(x * kBlock + y) * kBlock + z] = kept;
      }
  return distance;
}

}  // namespace rsec::detail
