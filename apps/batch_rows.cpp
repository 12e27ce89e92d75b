#include "batch_rows.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

namespace rsec::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

double num(const json& j, const char* key) { return j.contains(key) && j[key].is_number() ? j[key].get<double>() : 0.0; }

Row flatten(const json& j) {
  const json& o = j["original"];
  Row r;
  r.setting = o.value("setting", "");
  r.scenario = o.value("scenario", "");
  r.run = o.value("run", 0u);
  r.seed = o.value("seed", std::uint64_t{0});
  r.kind = j.value("kind", "");
  r.original_vertices = num(o, "vertices");
  r.original_edges = num(o, "edges");
  r.original_length = num(o, "mean_length");
  r.original_connectivity = num(o, "connectivity");
  if (r.kind == "original") {
    r.vertices = r.original_vertices, r.edges = r.original_edges, r.connectivity = r.original_connectivity;
    r.answered = num(o, "answered_share"), r.query_seconds = num(o, "mean_query_seconds");
    r.sparsify_seconds = num(j, "generate_seconds"), r.collision_checks = num(j, "generate_collision_checks");
    return r;
  }
  const json& p = j["parameters"];
  r.heuristic = p.value("heuristic", "");
  r.drift = num(p, "drift");
  r.k = num(p, "k");
  const json& e = j["evaluation"];
  const json& c = j["comparison"];
  r.vertices = num(e, "vertices"), r.edges = num(e, "edges"), r.answered = num(e, "answered_share");
  r.connectivity = num(e, "connectivity"), r.query_seconds = num(e, "mean_query_seconds");
  r.compression = num(c, "compression"), r.degradation = num(c, "path_degradation");
  r.mean_ratio = num(c, "mean_query_ratio"), r.worst_ratio = num(c, "worst_query_ratio");
  r.sparsify_seconds = num(j, "sparsify_seconds"), r.collision_checks = num(j, "collision_checks");
  return r;
}

}  // namespace

BatchRows readRows(const std::string& out) {
  BatchRows rows;
  if (!fs::exists(out)) return rows;
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.path().extension() == ".json" && e.path().parent_path().filename() == "jobs") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::ifstream in(f);
    json j = json::parse(in, nullptr, false);
    if (j.is_object() && j.contains("original")) {
      j.erase("lengths");  // per-query data stays in the job file
      rows.emplace_back(j, flatten(j));
    }
  }
  return rows;
}

std::vector<std::string> settingsOf(const BatchRows& rows) {
  std::set<std::string> names;
  for (const auto& [_, r] : rows) names.insert(r.setting);
  std::vector<std::string> ordered(names.begin(), names.end());
  const auto rank = [](const std::string& s) { return s == "normal" ? 0 : s == "dense" ? 1 : 2; };
  std::stable_sort(ordered.begin(), ordered.end(), [&](const auto& a, const auto& b) { return rank(a) < rank(b); });
  return ordered;
}

}  // namespace rsec::app
