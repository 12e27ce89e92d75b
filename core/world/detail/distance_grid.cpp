#include "rsec/core/world/detail/distance_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rsec::detail {

namespace {

// Squared distances are found to far better than this relative error.
constexpr double kBeyondRounding = 1 + 1e-9;

// The fill's innermost routine in plain scalars rather than Eigen: the
// sanitizers' checks on Eigen's small expressions made it some 20x slower
// under ASan + UBSan. The operations, and so the rounding, are Eigen's.
struct Vec {
  double x, y, z;
};
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec operator*(double s, Vec a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double squared(Vec a) { return dot(a, a); }
Vec cross(Vec a, Vec b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Vec vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

double squaredToSegment(Vec p, Vec a, Vec b) {
  const Vec ab = b - a, ap = p - a;
  const double length = squared(ab);
  const double t = length > 0 ? std::clamp(dot(ap, ab) / length, 0.0, 1.0) : 0.0;
  return squared(ap - t * ab);
}

// Ericson's closest point on a triangle (Real-Time Collision Detection,
// 5.1.5), as a squared distance. Its regions assume an area: a triangle
// without one is its three edges.
double squaredDistance(const Eigen::Vector3d& point, const std::array<Eigen::Vector3d, 3>& t) {
  const Vec p = vec(point), a = vec(t[0]), b = vec(t[1]), c = vec(t[2]);
  const Vec ab = b - a, ac = c - a, ap = p - a, bp = p - b, cp = p - c;
  if (!(squared(cross(ab, ac)) > 1e-20 * squared(ab) * squared(ac)))
    return std::min(std::min(squaredToSegment(p, a, b), squaredToSegment(p, b, c)), squaredToSegment(p, c, a));
  const double d1 = dot(ab, ap), d2 = dot(ac, ap), d3 = dot(ab, bp), d4 = dot(ac, bp), d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d1 <= 0 && d2 <= 0) return squared(ap);
  if (d3 >= 0 && d4 <= d3) return squared(bp);
  if (d6 >= 0 && d5 <= d6) return squared(cp);
  const double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return squared(ap - d1 / (d1 - d3) * ab);
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return squared(ap - d2 / (d2 - d6) * ac);
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return squared(bp - (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b));
  const double area = va + vb + vc;
  return squared(ap - (vb / area) * ab - (vc / area) * ac);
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
  struct Near {
    double block;  // squared, from its box to the block's
    std::size_t t;
  };
  std::vector<Near> near;
  for (const std::size_t t : candidates)
    if (const double d = boxes_[t].squaredExteriorDistance(block); d <= farthest) near.push_back({d, t});
  std::sort(near.begin(), near.end(), [](const Near& a, const Near& b) { return a.block < b.block; });
  const double slack = 1e-12 * (lo.cwiseAbs().maxCoeff() + kBlock * spacing_ + cap_);
  auto distance = std::make_unique<float[]>(kBlockPoints);
  for (long x = 0; x < kBlock; ++x)
    for (long y = 0; y < kBlock; ++y)
      for (long z = 0; z < kBlock; ++z) {
        const Eigen::Vector3d p = lo + (Eigen::Array3d(x, y, z) * spacing_).matrix();
        double least = cap_ * cap_;  // squared
        // A triangle is no nearer than its box: one whose box is beyond the
        // least so far (by more than rounding) cannot lower it, nor can any
        // after the first whose box is that far from the whole block.
        for (const Near& n : near) {
          if (n.block > least * kBeyondRounding) break;
          if (boxes_[n.t].squaredExteriorDistance(p) > least * kBeyondRounding) continue;
          least = std::min(least, squaredDistance(p, triangles_[n.t]));
        }
        const double d = std::max(0.0, std::sqrt(least) - slack);
        float kept = static_cast<float>(d);
        if (kept > d) kept = std::nextafter(kept, 0.0f);
        distance[(x * kBlock + y) * kBlock + z] = kept;
      }
  return distance;
}

}  // namespace rsec::detail
