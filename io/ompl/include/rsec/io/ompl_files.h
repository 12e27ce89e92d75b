#pragma once
// OMPL's roadmap files, for users who already have roadmaps or want ours in
// OMPL: PlannerDataStorage archives (Boost binary; what OMPL's PRM family and
// MoveIt save) and GraphML (PlannerData::printGraphML). States are in the
// scenario's space: SE(3) (OMPL's SE3StateSpace of its bounds) or a robot's
// joints (a RealVectorStateSpace of its limits, ompl_bridge.h); weights are
// recomputed with rsec's metric (OMPL's distance in both). Sc below is
// Scenario or RobotScenario. Errors name the file: InputError on read,
// OutputError on write.
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "rsec/core/graph/roadmap.h"
#include "rsec/core/world/scenario.h"

namespace rsec {

template <class G>
struct BasicImportedRoadmap {
  G roadmap;  // original vertices (each its own ancestor)
  std::size_t archive_vertices = 0, archive_edges = 0;  // directed, as OMPL stores them
  std::size_t weights_changed = 0;  // stored weights that differed from our metric's
  bool moveit_layout = false;       // a robot's archive in MoveIt's layout (moveit_state_space.h)
};
using ImportedRoadmap = BasicImportedRoadmap<Roadmap>;
template <class Sc>
using ImportedRoadmapOf = BasicImportedRoadmap<typename Sc::Roadmap>;

// Reads a PlannerDataStorage archive with the strict parser of
// planner_data_archive.h; its states are deserialized by OMPL's own state
// space for the scenario, whose signature the archive must carry (an
// SE(3) archive is refused for a robot, and one of 6 joints for a robot of
// 7), or for a robot by MoveIt's layout of its joints (MoveIt's
// store_planner_data: moveit_state_space.h). Every state must be finite, an SE(3) one with a unit quaternion
// (normalised when within 1e-6 of unit norm), as rsec's own reader
// requires; states outside the bounds, in collision, and edges in collision
// are left for findDefects (roadmap_check.h).
template <class Sc>
ImportedRoadmapOf<Sc> importPlannerData(const std::string& path, const Sc& s);
// The same from the file's bytes in memory (`name` is named in errors).
template <class Sc>
ImportedRoadmapOf<Sc> importPlannerDataImage(const std::string& name, std::span<const std::byte> bytes, const Sc& s);

// Reads PlannerData::printGraphML's output: nodes with a "coords" string
// (x,y,z,qx,qy,qz,qw, or the joint values, printed to 6 significant digits,
// so a quaternion is normalised again) and edges.
// The XML is scanned before Boost's parser reads it: no DTD or entities, at
// most 16 levels of nesting, one vertex per <node> element.
template <class Sc>
ImportedRoadmapOf<Sc> importGraphML(const std::string& path, const Sc& s);
template <class Sc>
ImportedRoadmapOf<Sc> importGraphMLImage(const std::string& name, std::string_view text, const Sc& s);

// Written atomically; each undirected edge as both directions (as OMPL's PRM
// stores it). `moveit_layout`: a robot's states as MoveIt stores a group's
// (a tag of -1, then the joint values), for MoveIt's load_planner_data.
template <class Sc>
void exportPlannerData(const std::string& path, const typename Sc::Roadmap& g, const Sc& s, bool moveit_layout = false);
template <class Sc>
void exportGraphML(const std::string& path, const typename Sc::Roadmap& g, const Sc& s);

}  // namespace rsec
