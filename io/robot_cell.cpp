#include "rsec/io/robot_cell.h"

#include <algorithm>

#include "rsec/io/errors.h"

namespace rsec {

const SrdfGroup* chooseGroup(const std::vector<SrdfGroup>& groups, const std::string& asked, const std::string& file,
                             const std::string& field) {
  std::string names;
  for (const auto& g : groups) names += (names.empty() ? "" : ", ") + g.name;
  if (!asked.empty()) {
    for (const auto& g : groups)
      if (g.name == asked) return &g;
    throw InputError(file, field, "no group '" + asked + "' in the SRDF (" + (names.empty() ? "it has none" : names) + ")");
  }
  std::vector<const SrdfGroup*> chains;
  for (const auto& g : groups)
    if (g.chain) chains.push_back(&g);
  if (chains.size() > 1) {
    std::string list;
    for (const auto* g : chains) list += (list.empty() ? "" : ", ") + g->name;
    throw InputError(file, field, "the SRDF has several chain groups (" + list + "): name one with group = NAME");
  }
  return chains.empty() ? nullptr : chains.front();
}

AllowedFromScene allowedContacts(const RobotModel& robot, const std::vector<WorldObject>& objects,
                                 std::vector<std::pair<int, int>> disabled, const PlanningSceneFile* scene) {
  AllowedFromScene out;
  out.allowed.links = std::move(disabled);
  if (!scene) return out;
  const auto object = [&](const std::string& name) {
    for (std::size_t i = 0; i < objects.size(); ++i)
      if (objects[i].name == name) return static_cast<int>(i);
    return -1;
  };
  const int links = static_cast<int>(robot.links().size()), count = static_cast<int>(objects.size());
  const auto allow = [&](const std::string& a, const std::string& b) {
    const int la = robot.linkIndex(a), lb = robot.linkIndex(b), oa = object(a), ob = object(b);
    if (la >= 0 && lb >= 0) out.allowed.links.emplace_back(la, lb);
    else if (la >= 0 && ob >= 0) out.allowed.link_objects.emplace_back(la, ob);
    else if (lb >= 0 && oa >= 0) out.allowed.link_objects.emplace_back(lb, oa);
    else return ++out.unknown, void();
    ++out.used;
  };
  for (const auto& [a, b] : scene->allowed) allow(a, b);
  for (const auto& name : scene->allowed_always) {
    if (const int l = robot.linkIndex(name); l >= 0) {
      for (int other = 0; other < links; ++other)
        if (other != l) out.allowed.links.emplace_back(l, other);
      for (int o = 0; o < count; ++o) out.allowed.link_objects.emplace_back(l, o);
      ++out.used;
    } else if (const int o = object(name); o >= 0) {
      for (int l2 = 0; l2 < links; ++l2) out.allowed.link_objects.emplace_back(l2, o);
      ++out.used;
    } else {
      ++out.unknown;
    }
  }
  return out;
}

JointState jointStateOf(const RobotModel& robot, const std::map<std::string, double>& values, const std::string& file,
                        const std::string& field) {
  JointState q(static_cast<Eigen::Index>(robot.activeJoints().size()));
  for (std::size_t i = 0; i < robot.activeJoints().size(); ++i) {
    const std::string& name = robot.joints()[robot.activeJoints()[i]].name;
    const auto it = values.find(name);
    if (it == values.end()) throw InputError(file, field, "no value for joint " + name);
    q[static_cast<Eigen::Index>(i)] = it->second;
  }
  return q;
}

JointState goalStateOf(const RobotModel& robot, const std::vector<JointGoal>& goal, const std::string& file) {
  std::map<std::string, double> positions;
  for (const JointGoal& g : goal) {
    const int j = [&] {
      for (const int a : robot.activeJoints())
        if (robot.joints()[a].name == g.joint) return a;
      return -1;
    }();
    double p = g.position;
    if (j >= 0 && robot.joints()[j].type != JointType::kContinuous) {
      const RobotJoint& joint = robot.joints()[j];
      // Within tolerance of the position, the goal region may reach inside the limits.
      if (p < joint.lower && p + g.tolerance_above >= joint.lower) p = joint.lower;
      if (p > joint.upper && p - g.tolerance_below <= joint.upper) p = joint.upper;
    }
    positions[g.joint] = p;
  }
  return jointStateOf(robot, positions, file, "goal_constraints[0].joint_constraints");
}

}  // namespace rsec
