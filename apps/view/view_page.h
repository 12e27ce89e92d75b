#pragma once
// `rsec view`'s page: one self-contained HTML file (three.js and all data
// inside, no network needed) showing a scene in the workspace: the world's
// mesh, each roadmap's vertices and edges in its own colour with a toggle,
// and the robot (its links) moving along each roadmap's answer to the
// scenario's query. What a scenario of either kind puts in it is
// view_scene.h's; the page's script is apps/view/view_template.html.
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "rsec/core/world/mesh.h"
#include "rsec/core/graph/roadmap.h"

namespace rsec::app {

struct ViewPose {
  Eigen::Vector3d t;
  Eigen::Quaterniond q;
};

struct ViewRoadmap {
  std::string name;
  std::vector<Eigen::Vector3d> points;  // each vertex (compacted ids) where it is drawn
  std::vector<double> states;           // each vertex's state, ViewScene::state_names.size() numbers (the hover)
  std::vector<std::pair<VertexId, VertexId>> edges;
  std::optional<double> compression;    // against its input, when recorded
  // The robot along the start/goal query's answer: frames, each a pose per
  // link (the page interpolates between frames); its length in the metric.
  std::optional<std::vector<std::vector<ViewPose>>> path;
  double path_length = 0;
};

struct ViewScene {
  std::string name;
  Eigen::AlignedBox3d box;                 // what the camera frames
  TriangleMesh world;
  std::vector<TriangleMesh> links;         // the robot's, each in its own frame
  std::vector<std::string> state_names;    // x y z qx qy qz qw, or the joints' names
  std::string points_are;                  // what a vertex's point is, for the panel
  std::vector<ViewRoadmap> roadmaps;
};

// Above this many edges a roadmap's edges are thinned evenly (the page says
// so): a million line segments make a browser crawl.
inline constexpr std::size_t kMaxViewEdges = 300000;

// The page, given three.js's source (Debian's libjs-three).
std::string viewPage(const ViewScene& scene, const std::string& three_js);

}  // namespace rsec::app
