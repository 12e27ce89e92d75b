// How far a per-link certificate could reach on a robot, at best, before
// building one. Today's certificate compares the robot's clearance (the
// least over every checked pair) with the largest displacement of any link
// point (RobotModel::displacementBound). A per-link one would compare each
// pair's own distance with that pair's own displacement. Here each pair's
// displacement is the *actual* one over the first segment from the state,
// from forward kinematics of its links' mesh vertices: no sound bound over
// that segment can be smaller, so the coverage printed (distance over that
// displacement, in segments) is what any per-link certificate could reach
// at best, up to how the motion bends over the segments after it.
//
// The motions are the edges of a PRM* roadmap of the scenario (1,000
// vertices), from each edge's first end. Coverage is in segments of the
// motion: below 1, a certificate at a state certifies none of its neighbours.
//   build/perf/link_coverage [SCENARIO (a robot .cfg or built-in name; panda_shelf)] [EDGES (2000)]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "rsec/core/base/executor.h"
#include "rsec/core/prm/prm_star.h"
#include "rsec/core/world/detail/fcl_models.h"
#include "rsec/io/scenario_file.h"

namespace {

using namespace rsec;

fcl::Transform3d fclPose(const Eigen::Isometry3d& p) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = p.linear();
  t.translation() = p.translation();
  return t;
}

// Each link's geometry, as FCL models and as points to move.
struct Links {
  std::vector<std::optional<detail::Geometry>> models;
  std::vector<std::vector<Eigen::Vector3d>> points;
};

Links linksOf(const RobotModel& robot) {
  Links l;
  for (const RobotLink& link : robot.links()) {
    l.models.emplace_back(link.hasGeometry() ? std::optional<detail::Geometry>(std::in_place, link.collision, link.shapes)
                                             : std::nullopt);
    l.points.push_back(link.displayMesh().vertices);
  }
  return l;
}

// The largest distance a point of a link moves from pose a to pose b (both
// in one frame: the world's, or the other link's of a pair).
double moved(const std::vector<Eigen::Vector3d>& points, const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  double most = 0;
  for (const auto& x : points) most = std::max(most, (a * x - b * x).norm());
  return most;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

int main(int argc, char** argv) {
  const std::string name = argc > 1 ? argv[1] : "panda_shelf";
  const std::size_t wanted = argc > 2 ? std::stoul(argv[2]) : 2000;
  const RobotScenario s = loadRobotScenario(name, EndpointCheck::Skip);
  const RobotCollisionWorld& world = *s.world;
  const RobotModel& robot = world.robot();
  PrmSettings prm;
  prm.vertices = 1000;
  const SerialExecutor serial;
  const auto g = JointPrmStar(s, prm, serial).build();
  std::vector<std::pair<VertexId, VertexId>> edges;
  g.forEachEdge([&](VertexId u, VertexId v, double) { edges.emplace_back(u, v); });
  const std::size_t stride = std::max<std::size_t>(1, edges.size() / wanted);

  const Links links = linksOf(robot);
  std::vector<detail::Geometry> objects;
  for (const WorldObject& o : world.objects()) objects.emplace_back(o.mesh, o.shapes);
  const fcl::Transform3d identity = fcl::Transform3d::Identity();

  // The per-pair coverage at `from` towards `to` (n segments); whether the
  // closest pair is two links.
  const auto perPair = [&](const JointState& from, const JointState& to, unsigned n, bool& self) {
    const JointState next = s.space.interpolate(from, to, 1.0 / n);
    const auto pa = robot.linkPoses(from), pn = robot.linkPoses(next);
    double best = std::numeric_limits<double>::infinity(), least_distance = best;
    for (const auto& [l, o] : world.objectPairs()) {
      const double d = detail::distanceLowerBound(*links.models[l], fclPose(pa[l]), objects[o], identity, 0.0);
      const double m = moved(links.points[l], pa[l], pn[l]);
      if (m > 0) best = std::min(best, d / m);
      if (d < least_distance) least_distance = d, self = false;
    }
    for (const auto& [x, y] : world.selfPairs()) {
      const double d =
          detail::distanceLowerBound(*links.models[x], fclPose(pa[x]), *links.models[y], fclPose(pa[y]), 0.0);
      // x's points as y sees them: only the joints between the two move them.
      const double m = moved(links.points[x], pa[y].inverse() * pa[x], pn[y].inverse() * pn[x]);
      if (m > 0) best = std::min(best, d / m);
      if (d < least_distance) least_distance = d, self = true;
    }
    return best;
  };

  std::vector<double> whole, per_pair, segments;
  std::size_t closest_self = 0, measured = 0;
  double interior = 0, certified = 0;  // interior states of the motions, and those both ends could certify
  for (std::size_t e = 0; e < edges.size(); e += stride) {
    const JointState& a = g.state(edges[e].first);
    const JointState& b = g.state(edges[e].second);
    const unsigned n = s.space.validSegmentCount(a, b);
    if (n < 2) continue;
    whole.push_back(world.clearance(a) / (world.displacementBound(a, b) / n));
    bool self = false, ignored = false;
    const double at_a = perPair(a, b, n, self), at_b = perPair(b, a, n, ignored);
    per_pair.push_back(at_a);
    segments.push_back(n);
    interior += n - 1;
    certified += std::min<double>(n - 1, std::floor(at_a) + std::floor(at_b));
    closest_self += self;
    ++measured;
  }
  const auto share_at_least = [](const std::vector<double>& v, double x) {
    return static_cast<double>(std::count_if(v.begin(), v.end(), [&](double c) { return c >= x; })) /
           static_cast<double>(std::max<std::size_t>(1, v.size()));
  };
  std::printf("%s: %zu motions (edges of a 1000-vertex PRM*), coverage in segments of the motion\n", name.c_str(),
              measured);
  std::printf("%-34s %8s %8s %8s %10s %10s\n", "certificate", "p10", "median", "p90", "share >= 1", "share >= 4");
  for (const auto& [label, v] : {std::pair{"whole robot (today's)", &whole},
                                 std::pair{"per pair, actual displacement", &per_pair}})
    std::printf("%-34s %8.3f %8.3f %8.3f %10.3f %10.3f\n", label, quantile(*v, 0.1), quantile(*v, 0.5),
                quantile(*v, 0.9), share_at_least(*v, 1), share_at_least(*v, 4));
  std::printf("segments per motion: median %.0f; the ends' per-pair certificates could skip %.1f %% of the "
              "interior states at best (collision checks cut %.2fx)\n",
              quantile(segments, 0.5), 100.0 * certified / interior, interior / (interior - certified));
  std::printf("closest pair is two links of the robot in %.1f %% of the states\n",
              100.0 * static_cast<double>(closest_self) / static_cast<double>(std::max<std::size_t>(1, measured)));
}
