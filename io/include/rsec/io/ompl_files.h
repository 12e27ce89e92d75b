#pragma once
// OMPL's roadmap files, for users who already have roadmaps or want ours in
// OMPL: PlannerDataStorage archives (Boost binary; what OMPL's PRM family and
// MoveIt save) and GraphML (PlannerData::printGraphML). States are SE(3) on
// the scenario's space; weights are recomputed with rsec's metric (OMPL's
// SE3 distance). Errors name the file: InputError on read, OutputError on write.
#include <string>

#include "rsec/core/roadmap.h"
#include "rsec/core/scenario.h"

namespace rsec {

struct ImportedRoadmap {
  Roadmap roadmap;  // original vertices (each its own ancestor)
  std::size_t archive_vertices = 0, archive_edges = 0;  // directed, as OMPL stores them
  std::size_t weights_changed = 0;  // stored weights that differed from our metric's
};

// Loads with OMPL's own PlannerDataStorage on the scenario's SE(3) space.
ImportedRoadmap importPlannerData(const std::string& path, const Scenario& s);

// Reads PlannerData::printGraphML's output: nodes with a "coords" string
// (x,y,z,qx,qy,qz,qw, printed to 6 significant digits, so the quaternion is
// normalised again) and edges.
ImportedRoadmap importGraphML(const std::string& path, const Scenario& s);

// Written atomically; each undirected edge as both directions (as OMPL's PRM stores it).
void exportPlannerData(const std::string& path, const Roadmap& g, const Scenario& s);
void exportGraphML(const std::string& path, const Roadmap& g, const Scenario& s);

}  // namespace rsec
