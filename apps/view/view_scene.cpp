#include "view/view_scene.h"

#include <cmath>

namespace rsec::app {

namespace {

ViewPose poseOf(const Eigen::Isometry3d& x) { return {x.translation(), Eigen::Quaterniond(x.rotation())}; }

// The links the page draws: those with geometry, in link order.
std::vector<int> drawnLinks(const RobotModel& robot) {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(robot.links().size()); ++i)
    if (robot.links()[i].hasGeometry()) out.push_back(i);
  return out;
}

int wristLink(const RobotModel& robot) { return robot.joints()[robot.activeJoints().back()].child; }

std::vector<ViewPose> drawnPoses(const RobotModel& robot, const JointState& q) {
  const auto poses = robot.linkPoses(q);
  std::vector<ViewPose> out;
  for (int link : drawnLinks(robot)) out.push_back(poseOf(poses[link]));
  return out;
}

// Frames along the path, a joint-space step of at most 1 % of the diagonal
// apart, so that interpolating link poses between them stays on the motion.
std::vector<std::vector<ViewPose>> framesOf(const RobotScenario& s, const std::vector<JointState>& path) {
  const RobotModel& robot = s.world->robot();
  std::vector<std::vector<ViewPose>> frames;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double steps = std::max(1.0, std::ceil(s.space.distance(path[i], path[i + 1]) / (0.01 * s.diagonal())));
    for (double k = 0; k < steps; ++k) frames.push_back(drawnPoses(robot, s.space.interpolate(path[i], path[i + 1], k / steps)));
  }
  frames.push_back(drawnPoses(robot, path.back()));
  return frames;
}

std::vector<std::vector<ViewPose>> framesOf(const Scenario&, const std::vector<State>& path) {
  std::vector<std::vector<ViewPose>> frames;
  for (const State& x : path) frames.push_back({{x.t, x.q}});
  return frames;
}

// Where a vertex is drawn, and its state's numbers for the hover.
Eigen::Vector3d pointOf(const Scenario&, const State& x) { return x.t; }
Eigen::Vector3d pointOf(const RobotScenario& s, const JointState& q) {
  return s.world->robot().linkPoses(q)[wristLink(s.world->robot())].translation();
}
void appendValues(std::vector<double>& out, const State& x) {
  out.insert(out.end(), {x.t.x(), x.t.y(), x.t.z(), x.q.x(), x.q.y(), x.q.z(), x.q.w()});
}
void appendValues(std::vector<double>& out, const JointState& q) { out.insert(out.end(), q.data(), q.data() + q.size()); }

}  // namespace

ViewScene viewSceneOf(const Scenario& s, const TriangleMesh& robot, const TriangleMesh& world) {
  return {s.name, Eigen::AlignedBox3d(s.space.bounds().min, s.space.bounds().max), world, {robot},
          {"x", "y", "z", "qx", "qy", "qz", "qw"}, "positions", {}};
}

ViewScene viewSceneOf(const RobotScenario& s, const TriangleMesh& world) {
  const RobotModel& robot = s.world->robot();
  ViewScene out{s.name, {}, world, {}, {}, "wrist positions (" + robot.links()[wristLink(robot)].name + ")", {}};
  for (const auto& v : world.vertices) out.box.extend(v);
  const auto poses = drawnPoses(robot, s.start);
  const auto links = drawnLinks(robot);
  for (std::size_t i = 0; i < links.size(); ++i) {
    out.links.push_back(robot.links()[links[i]].displayMesh());
    for (const auto& v : out.links.back().vertices) out.box.extend(poses[i].t + poses[i].q * v);
  }
  for (const JointLimits& j : s.space.joints()) out.state_names.push_back(j.name);
  return out;
}

template <class Sc>
ViewRoadmap viewRoadmapOf(const Sc& s, const std::string& name, const typename Sc::Roadmap& roadmap,
                          std::optional<double> compression,
                          const std::optional<std::vector<typename Sc::State>>& path) {
  const auto g = roadmap.compacted();
  ViewRoadmap out{name, {}, {}, {}, compression, std::nullopt, 0};
  for (VertexId x = 0; x < g.idBound(); ++x) {
    out.points.push_back(pointOf(s, g.state(x)));
    appendValues(out.states, g.state(x));
  }
  g.forEachEdge([&](VertexId a, VertexId b, double) { out.edges.emplace_back(a, b); });
  if (path) {
    out.path = framesOf(s, *path);
    for (std::size_t k = 1; k < path->size(); ++k) out.path_length += g.distance((*path)[k - 1], (*path)[k]);
  }
  return out;
}

template ViewRoadmap viewRoadmapOf(const Scenario&, const std::string&, const Roadmap&, std::optional<double>,
                                   const std::optional<std::vector<State>>&);
template ViewRoadmap viewRoadmapOf(const RobotScenario&, const std::string&, const JointRoadmap&,
                                   std::optional<double>, const std::optional<std::vector<JointState>>&);

}  // namespace rsec::app
