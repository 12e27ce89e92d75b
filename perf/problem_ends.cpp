// Each problem's start and goal, picked in its own scene, as a problem set
// whose goals lie close to obstacles (as a grasp's do) rather than anywhere:
// for every sceneNNNN.yaml of SET (or of its class folders), a random valid
// start and a random valid goal of clearance below --near (to the world or
// the arm itself), at least --min-distance apart in joint space, written as
// requestNNNN.yaml beside the scene (a MotionPlanRequest with a joint goal).
//   problem_ends ROBOT.cfg SET [--near 0.02] [--min-distance 2] [--seed 1]
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "rsec/core/base/random.h"
#include "rsec/io/scenario_file.h"

namespace {

namespace fs = std::filesystem;
using namespace rsec;

struct Settings {
  double near = 0.02, min_distance = 2.0;
  std::uint64_t seed = 1;
};

// A valid state of the scene for which `accept` holds; throws after many draws.
template <class Accept>
JointState draw(const RobotScenario& s, Rng& rng, Accept&& accept) {
  for (int i = 0; i < 2'000'000; ++i)
    if (const JointState q = s.space.sampleUniform(rng); s.world->isValid(q) && accept(q)) return q;
  throw std::runtime_error(s.source + ": no state found");
}

std::string request(const RobotScenario& s, const JointState& start, const JointState& goal) {
  std::string names, values, goals;
  const auto& joints = s.space.joints();
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    names += (i ? ", " : "") + joints[i].name;
    values += (i ? ", " : "") + std::to_string(start[k]);
    goals += "      - {joint_name: " + joints[i].name + ", position: " + std::to_string(goal[k]) + "}\n";
  }
  return "group_name: " + s.group + "\nallowed_planning_time: 5\nstart_state:\n  joint_state:\n    name: [" + names +
         "]\n    position: [" + values + "]\ngoal_constraints:\n  - joint_constraints:\n" + goals;
}

void writeEnds(const std::string& robot, const fs::path& scene, const Settings& o, std::uint64_t index) {
  const RobotScenario s = loadRobotScenario(robot, EndpointCheck::Skip, nullptr, {scene.string(), ""});
  Rng rng(mixBits(o.seed * 0x9e37 + index));
  const JointState start = draw(s, rng, [](const JointState&) { return true; });
  const JointState goal = draw(s, rng, [&](const JointState& q) {
    return s.space.distance(start, q) >= o.min_distance && s.world->clearance(q) < o.near;
  });
  const std::string number = std::regex_replace(scene.filename().string(), std::regex(R"(scene(\d+)\.yaml)"), "$1");
  std::ofstream(scene.parent_path() / ("request" + number + ".yaml")) << request(s, start, goal);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: problem_ends ROBOT.cfg SET [--near M] [--min-distance D] [--seed S]\n");
    return 2;
  }
  Settings o;
  for (int i = 3; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--near")) o.near = std::stod(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--min-distance")) o.min_distance = std::stod(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--seed")) o.seed = std::stoull(argv[i + 1]);
  }
  std::uint64_t index = 0, written = 0;
  static const std::regex kScene(R"(scene\d+\.yaml)");
  for (const auto& e : fs::recursive_directory_iterator(argv[2]))
    if (e.is_regular_file() && std::regex_match(e.path().filename().string(), kScene))
      writeEnds(argv[1], e.path(), o, index++), ++written;
  std::printf("problem_ends: %llu requests written under %s (goals of clearance below %g)\n",
              static_cast<unsigned long long>(written), argv[2], o.near);
}
