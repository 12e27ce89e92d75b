#pragma once
// `rsec view`'s page: one self-contained HTML file (three.js and all data
// inside, no network needed) showing a scenario's meshes and roadmaps, each
// in its own colour with a toggle, and the robot moving along each
// roadmap's answer to the scenario's query. The page's script is
// apps/view_template.html.
#include <optional>
#include <string>
#include <vector>

#include "rsec/core/mesh.h"
#include "rsec/core/roadmap.h"
#include "rsec/core/scenario.h"

namespace rsec::app {

struct ViewRoadmap {
  std::string name;
  const Roadmap* roadmap;
  std::optional<double> compression;           // against its input, when recorded
  std::optional<std::vector<State>> path;      // the start/goal query's answer
};

// Above this many edges a roadmap's edges are thinned evenly (the page says
// so): a million line segments make a browser crawl.
inline constexpr std::size_t kMaxViewEdges = 300000;

// The page, given three.js's source (Debian's libjs-three).
std::string viewPage(const Scenario& s, const TriangleMesh& robot, const TriangleMesh& world,
                     const std::vector<ViewRoadmap>& roadmaps, const std::string& three_js);

}  // namespace rsec::app
