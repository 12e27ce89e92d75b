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

std::vector<float> floatsOf(const std::vector<Eigen::Vector3d>& points) {
  std::vector<float> out;
  for (const auto& p : points) out.insert(out.end(), {float(p.x()), float(p.y()), float(p.z())});
  return out;
}

// Frames × links × (x, y, z, qx, qy, qz, qw).
std::vector<float> floatsOf(const std::vector<std::vector<ViewPose>>& frames) {
  std::vector<float> out;
  for (const auto& frame : frames)
    for (const ViewPose& p : frame)
      out.insert(out.end(), {float(p.t.x()), float(p.t.y()), float(p.t.z()), float(p.q.x()), float(p.q.y()),
                             float(p.q.z()), float(p.q.w())});
  return out;
}

nlohmann::json roadmapJson(const ViewRoadmap& v) {
  const std::size_t stride = edgeStride(v.edges.size());
  std::vector<std::uint32_t> edges;
  for (std::size_t i = 0; i < v.edges.size(); i += stride) edges.insert(edges.end(), {v.edges[i].first, v.edges[i].second});
  const std::vector<float> states(v.states.begin(), v.states.end());
  nlohmann::json j = {{"name", v.name},
                      {"positions", base64(floatsOf(v.points))},
                      {"states", base64(states)},
                      {"edges", base64(edges)},
                      {"vertex_count", v.points.size()},
                      {"edge_count", v.edges.size()},
                      {"edges_shown", edges.size() / 2},
                      {"compression", v.compression.value_or(0.0)}};
  if (v.path) j["path"] = base64(floatsOf(*v.path)), j["path_length"] = v.path_length;
  return j;
}

void replace(std::string& text, const std::string& marker, const std::string& by) {
  text.replace(text.find(marker), marker.size(), by);
}

}  // namespace

std::string viewPage(const ViewScene& scene, const std::string& three_js) {
  nlohmann::json data = {{"scenario", scene.name},
                         {"bounds",
                          {{"min", {scene.box.min().x(), scene.box.min().y(), scene.box.min().z()}},
                           {"max", {scene.box.max().x(), scene.box.max().y(), scene.box.max().z()}}}},
                         {"links", nlohmann::json::array()},
                         {"world", meshJson(scene.world)},
                         {"state_names", scene.state_names},
                         {"points_are", scene.points_are},
                         {"roadmaps", nlohmann::json::array()},
                         {"notes", nlohmann::json::array()}};
  for (const auto& link : scene.links) data["links"].push_back(meshJson(link));
  for (const auto& r : scene.roadmaps) {
    data["roadmaps"].push_back(roadmapJson(r));
    const auto& j = data["roadmaps"].back();
    if (j["edges_shown"] < j["edge_count"])
      data["notes"].push_back(r.name + ": showing " + j["edges_shown"].dump() + " of " + j["edge_count"].dump() +
                              " edges (one in " + std::to_string(edgeStride(r.edges.size())) +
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
