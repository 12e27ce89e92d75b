#pragma once
// What `rsec view` shows of a scenario and its roadmaps, by kind: a rigid
// body is one link whose pose is its state, each vertex drawn at its
// position; a robot is its links with geometry, posed by forward kinematics,
// each vertex drawn at its wrist (the frame of the link its last moving
// joint moves), and its path sampled finely enough in joint space that the
// page's interpolation between link poses follows the motion.
#include <optional>
#include <string>
#include <vector>

#include "rsec/core/world/scenario.h"
#include "view/view_page.h"

namespace rsec::app {

ViewScene viewSceneOf(const Scenario& s, const TriangleMesh& robot, const TriangleMesh& world);
ViewScene viewSceneOf(const RobotScenario& s, const TriangleMesh& world);

// Sc: Scenario or RobotScenario; `path`: the query's answer, if any.
template <class Sc>
ViewRoadmap viewRoadmapOf(const Sc& s, const std::string& name, const typename Sc::Roadmap& g,
                          std::optional<double> compression,
                          const std::optional<std::vector<typename Sc::State>>& path);

}  // namespace rsec::app
