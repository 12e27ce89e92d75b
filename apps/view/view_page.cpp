#include "view/view_page.h"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace rsec::app {

extern const char* const kViewTemplate;  // apps/view_template.html, compiled in (view_template.cpp.in)

namespace {

std::string base64(const void* data, std::size_t bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((bytes + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes; i += 3) {
    const unsigned n = p[i] << 16 | (i + 1 < bytes ? p[i + 1] << 8 : 0) | (i + 2 < bytes ? p[i + 2] : 0);
    out += kDigits[n >> 18 & 63];
    out += kDigits[n >> 12 & 63];
    out += i + 1 < bytes ? kDigits[n >> 6 & 63] : '=';
    out += i + 2 < bytes ? kDigits[n & 63] : '=';
  }
  return out;
}

template <typename T>
std::string base64(const std::vector<T>& v) {
  return base64(v.data(), v.size() * sizeof(T));
}

nlohmann::json meshJson(const TriangleMesh& m) {
  std::vector<float> positions;
  for (const auto& v : m.vertices) positions.insert(positions.end(), {float(v.x()), float(v.y()), float(v.z())});
  std::vector<std::uint32_t> indices;
  for (const auto& t : m.triangles) indices.insert(indices.end(), t.begin(), t.end());
  return {{"positions", base64(positions)}, {"indices", base64(indices)}};
}

// Every stride-th edge is drawn: 1 up to kMaxViewEdges edges.
std::size_t edgeStride(std::size_t edges) { return std::max<std::size_t>(1, (edges + kMaxViewEdges - 1) / kMaxViewEdges); }

void appendState(std::vector<float>& out, const State& s) {
  out.insert(out.end(), {float(s.t.x()), float(s.t.y()), float(s.t.z()), float(s.q.x()), float(s.q.y()),
                         float(s.q.z()), float(s.q.w())});
}

nlohmann::json roadmapJson(const ViewRoadmap& v, const SE3Space& space) {
  const Roadmap g = v.roadmap->compacted();
  std::vector<float> positions, rotations;
  for (VertexId x = 0; x < g.idBound(); ++x) {
    const State& s = g.state(x);
    positions.insert(positions.end(), {float(s.t.x()), float(s.t.y()), float(s.t.z())});
    rotations.insert(rotations.end(), {float(s.q.x()), float(s.q.y()), float(s.q.z()), float(s.q.w())});
  }
  const std::size_t stride = edgeStride(g.edgeCount());
  std::vector<std::uint32_t> edges;
  std::size_t i = 0;
  g.forEachEdge([&](VertexId a, VertexId b, double) {
    if (i++ % stride == 0) edges.insert(edges.end(), {a, b});
  });
  nlohmann::json j = {{"name", v.name},
                      {"positions", base64(positions)},
                      {"rotations", base64(rotations)},
                      {"edges", base64(edges)},
                      {"vertex_count", g.vertexCount()},
                      {"edge_count", g.edgeCount()},
                      {"edges_shown", edges.size() / 2},
                      {"compression", v.compression.value_or(0.0)}};
  if (v.path) {
    std::vector<float> states;
    double length = 0;
    for (std::size_t k = 0; k < v.path->size(); ++k) {
      appendState(states, (*v.path)[k]);
      if (k) length += space.distance((*v.path)[k - 1], (*v.path)[k]);
    }
    j["path"] = base64(states);
    j["path_length"] = length;
  }
  return j;
}

void replace(std::string& text, const std::string& marker, const std::string& by) {
  text.replace(text.find(marker), marker.size(), by);
}

}  // namespace

std::string viewPage(const Scenario& s, const TriangleMesh& robot, const TriangleMesh& world,
                     const std::vector<ViewRoadmap>& roadmaps, const std::string& three_js) {
  nlohmann::json data = {{"scenario", s.name},
                         {"bounds",
                          {{"min", {s.space.bounds().min.x(), s.space.bounds().min.y(), s.space.bounds().min.z()}},
                           {"max", {s.space.bounds().max.x(), s.space.bounds().max.y(), s.space.bounds().max.z()}}}},
                         {"robot", meshJson(robot)},
                         {"world", meshJson(world)},
                         {"roadmaps", nlohmann::json::array()},
                         {"notes", nlohmann::json::array()}};
  for (const auto& r : roadmaps) {
    data["roadmaps"].push_back(roadmapJson(r, s.space));
    const auto& j = data["roadmaps"].back();
    if (j["edges_shown"] < j["edge_count"])
      data["notes"].push_back(r.name + ": showing " + j["edges_shown"].dump() + " of " + j["edge_count"].dump() +
                              " edges (one in " + std::to_string(edgeStride(r.roadmap->edgeCount())) +
                              "), to keep the page responsive");
  }
  std::string page = kViewTemplate;
  // The data first: three.js's source could contain the other marker.
  std::string json = data.dump();
  for (std::size_t at = 0; (at = json.find("</", at)) != std::string::npos; at += 3) json.replace(at, 2, "<\\/");
  replace(page, "/*RSEC_SCENE_DATA*/", json);  // "<\/" keeps a name's "</script>" from ending the script
  replace(page, "/*RSEC_THREE_JS*/", three_js);
  return page;
}

}  // namespace rsec::app
