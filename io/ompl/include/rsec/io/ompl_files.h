#pragma once
// OMPL's roadmap files, for users who already have roadmaps or want ours in
// OMPL: PlannerDataStorage archives (Boost binary; what OMPL's PRM family and
// MoveIt save) and GraphML (PlannerData::printGraphML). States are SE(3) on
// the scenario's space; weights are recomputed with rsec's metric (OMPL's
// SE3 distance). Errors name the file: InputError on read, OutputError on write.
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "rsec/core/roadmap.h"
#include "rsec/core/scenario.h"

namespace rsec {

struct ImportedRoadmap {
  Roadmap roadmap;  // original vertices (each its own ancestor)
  std::size_t archive_vertices = 0, archive_edges = 0;  // directed, as OMPL stores them
  std::size_t weights_changed = 0;  // stored weights that differed from our metric's
};

// Reads a PlannerDataStorage archive with the strict parser of
// planner_data_archive.h; its states are deserialized by OMPL's own
// SE3StateSpace of the scenario's bounds. Every state must be finite with a
// unit quaternion (normalised when within 1e-6 of unit norm), as rsec's own
// reader requires; states outside the bounds, in collision, and edges in
// collision are left for findDefects (roadmap_check.h).
ImportedRoadmap importPlannerData(const std::string& path, const Scenario& s);
// The same from the file's bytes in memory (`name` is named in errors).
ImportedRoadmap importPlannerDataImage(const std::string& name, std::span<const std::byte> bytes, const Scenario& s);

// Reads PlannerData::printGraphML's output: nodes with a "coords" string
// (x,y,z,qx,qy,qz,qw, printed to 6 significant digits, so the quaternion is
// normalised again) and edges.
// The XML is scanned before Boost's parser reads it: no DTD or entities, at
// most 16 levels of nesting, one vertex per <node> element.
ImportedRoadmap importGraphML(const std::string& path, const Scenario& s);
ImportedRoadmap importGraphMLImage(const std::string& name, std::string_view text, const Scenario& s);

// Written atomically; each undirected edge as both directions (as OMPL's PRM stores it).
void exportPlannerData(const std::string& path, const Roadmap& g, const Scenario& s);
void exportGraphML(const std::string& path, const Roadmap& g, const Scenario& s);

}  // namespace rsec
