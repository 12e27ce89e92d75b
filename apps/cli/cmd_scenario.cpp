// rsec scenario info <name|path.cfg>
#include <cstdio>
#include <string>

#include "common/commands.h"
#include "rsec/core/base/stopwatch.h"
#include "rsec/io/errors.h"
#include "rsec/io/scenario_file.h"

namespace rsec::app {

namespace {

struct CheckRate {
  double per_second;
  double valid_share;
};

// Single-thread validity checks on uniform random states for a second.
template <typename Space, typename World>
CheckRate checkRate(const Space& space, const World& world) {
  Rng rng(mixBits(1));
  const Stopwatch clock;
  std::size_t n = 0, valid = 0;
  double elapsed = 0;
  while (elapsed < 1.0) {
    for (int i = 0; i < 256; ++i, ++n) valid += world.isValid(space.sampleUniform(rng));
    elapsed = clock.seconds();
  }
  return {static_cast<double>(n) / elapsed, static_cast<double>(valid) / static_cast<double>(n)};
}

// What `--certificates auto` decides here, and why.
void printCertificates(const CertificatePolicy& p) {
  std::printf("certificates  %s under auto: a clearance costs %.0f checks and covers %.2f motion segments (on at "
              "most %.0f checks and at least %.0f segment)\n",
              p.enabled ? "on" : "off", p.cost_ratio, p.coverage, kAutoMaxCostRatio, kAutoMinCoverage);
}

// "valid", or "INVALID (what collides with what)".
template <class Sc>
std::string validity(const Sc& s, const typename Sc::State& q) {
  const std::string why = s.world->whyInvalid(q);
  return why.empty() ? "valid" : "INVALID (" + why + ")";
}

std::string joints(const JointState& q) {
  std::string out;
  char value[32];
  for (const double v : q) std::snprintf(value, sizeof value, out.empty() ? "%g" : " %g", v), out += value;
  return out;
}

// The environment's objects by kind: "4 objects: 6 boxes, 1 sphere, 1 mesh of 12 triangles".
std::string objectsLine(const RobotCollisionWorld& world) {
  std::size_t counts[4] = {0, 0, 0, 0}, meshes = 0, triangles = 0;
  for (const WorldObject& o : world.objects()) {
    for (const Shape& s : o.shapes) ++counts[static_cast<int>(s.kind)];
    meshes += !o.mesh.triangles.empty(), triangles += o.mesh.triangles.size();
  }
  std::string out = std::to_string(world.objects().size()) + " object(s)";
  const char* kinds[] = {"box(es)", "sphere(s)", "cylinder(s)", "cone(s)"};
  std::string parts;
  for (int k = 0; k < 4; ++k)
    if (counts[k]) parts += (parts.empty() ? "" : ", ") + std::to_string(counts[k]) + " " + kinds[k];
  if (meshes) parts += (parts.empty() ? "" : ", ") + std::to_string(meshes) + " mesh(es) of " + std::to_string(triangles) + " triangles";
  return out + (parts.empty() ? "" : ": " + parts) + "; " + std::to_string(world.objectPairs().size()) +
         " link-object pairs checked";
}

int robotInfo(const std::string& which) {
  const RobotScenario s = loadRobotScenario(which, EndpointCheck::Skip);
  const RobotModel& robot = s.world->robot();
  std::size_t triangles = 0, shapes = 0, solid = 0;
  for (const RobotLink& l : robot.links())
    triangles += l.collision.triangles.size(), shapes += l.shapes.size(), solid += l.hasGeometry();
  std::printf("scenario      %s (%s), robot %s\n", s.name.c_str(), s.source.c_str(), robot.name().c_str());
  std::printf("links         %zu, %zu with %zu triangles and %zu primitives; %zu link pairs checked\n",
              robot.links().size(), solid, triangles, shapes, s.world->selfPairs().size());
  std::printf("group         %s\n", s.group.empty() ? "(none: every moving joint)" : s.group.c_str());
  std::printf("world         %s\n", objectsLine(*s.world).c_str());
  if (s.allowed_entries) std::printf("allowed       %zu entries of the scene's allowed collision matrix\n", s.allowed_entries);
  for (std::size_t k = 0; k < robot.activeJoints().size(); ++k) {
    const RobotJoint& j = robot.joints()[robot.activeJoints()[k]];
    const JointLimits& l = s.space.joints()[k];
    if (l.continuous)
      std::printf("joint %-7zu %s continuous, reach %.3f\n", k + 1, j.name.c_str(), robot.jointReach()[k]);
    else
      std::printf("joint %-7zu %s [%g, %g], reach %.3f\n", k + 1, j.name.c_str(), l.lower, l.upper, robot.jointReach()[k]);
  }
  std::printf("diagonal      %g (joint space)\n", s.diagonal());
  if (!s.has_query) {
    std::printf("start, goal   none (a robot without a query: no start, goal or request)\n");
  } else {
    std::printf("start         %s %s, clearance %.4g\n", joints(s.start).c_str(), validity(s, s.start).c_str(),
                s.world->clearance(s.start));
    std::printf("goal          %s %s, clearance %.4g\n", joints(s.goal).c_str(), validity(s, s.goal).c_str(),
                s.world->clearance(s.goal));
  }
  const CheckRate rate = checkRate(s.space, *s.world);
  std::printf("checks/s      %.0f (one thread, uniform random states, %.1f %% of them valid)\n", rate.per_second,
              100.0 * rate.valid_share);
  printCertificates(calibrateCertificates(s, CertificateMode::Auto));
  requireValidEndpoints(s);
  return 0;
}

int info(const std::string& which) {
  if (isRobotScenario(which)) return robotInfo(which);
  const Scenario s = loadScenario(which, EndpointCheck::Skip);
  const auto& b = s.space.bounds();
  std::printf("scenario      %s (%s)\n", s.name.c_str(), s.source.c_str());
  std::printf("triangles     robot %zu, world %zu\n", s.world->robotTriangles(), s.world->environmentTriangles());
  std::printf("bounds        [%g, %g] x [%g, %g] x [%g, %g], diagonal %g\n", b.min.x(), b.max.x(), b.min.y(),
              b.max.y(), b.min.z(), b.max.z(), b.diagonal());
  std::printf("start         (%g, %g, %g) %s\n", s.start.t.x(), s.start.t.y(), s.start.t.z(),
              validity(s, s.start).c_str());
  std::printf("goal          (%g, %g, %g) %s\n", s.goal.t.x(), s.goal.t.y(), s.goal.t.z(), validity(s, s.goal).c_str());
  std::printf("checks/s      %.0f (one thread, uniform random states)\n", checkRate(s.space, *s.world).per_second);
  printCertificates(calibrateCertificates(s, CertificateMode::Auto));
  requireValidEndpoints(s);
  return 0;
}

}  // namespace

void addScenarioCommand(CLI::App& app, Run& run) {
  auto* cmd = app.add_subcommand("scenario", "Inspect a scenario");
  cmd->require_subcommand(1);
  auto* info_cmd = cmd->add_subcommand(
      "info", "Print triangle counts, bounds, start/goal validity and collision checks per second; for a robot "
              "scenario (urdf=), its group, joints, limits, links, checked pairs, the world's objects by kind and "
              "the allowed collision entries a planning scene adds");
  auto which = std::make_shared<std::string>();
  info_cmd->add_option("scenario", *which, "Built-in name (easy, cubicles, bugtrap, alpha, panda_shelf) or path to a .cfg")
      ->required();
  info_cmd->callback([&run, which] { run = [which] { return info(*which); }; });
}

}  // namespace rsec::app
