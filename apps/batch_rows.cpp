#include "batch_rows.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include "rsec/io/errors.h"

namespace rsec::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Strict access to a job file's keys: a missing or mistyped one names the
// file and the key.
class Fields {
 public:
  Fields(const std::string& file, const json& j, std::string prefix = "") : file_(file), j_(j), prefix_(std::move(prefix)) {}
  Fields at(const char* key) const {
    if (!j_.contains(key) || !j_[key].is_object()) fail(key, "missing or not an object");
    return {file_, j_[key], prefix_ + key + "."};
  }
  double number(const char* key) const {
    if (!j_.contains(key) || !j_[key].is_number()) fail(key, "missing or not a number");
    return j_[key].get<double>();
  }
  std::uint64_t whole(const char* key) const {
    if (!j_.contains(key) || !j_[key].is_number_unsigned()) fail(key, "missing or not a whole number");
    return j_[key].get<std::uint64_t>();
  }
  std::string text(const char* key) const {
    if (!j_.contains(key) || !j_[key].is_string()) fail(key, "missing or not a string");
    return j_[key].get<std::string>();
  }
  bool has(const char* key) const { return j_.contains(key); }

 private:
  [[noreturn]] void fail(const char* key, const char* what) const { throw InputError(file_, prefix_ + key, what); }
  const std::string& file_;
  const json& j_;
  std::string prefix_;
};

JobResult flatten(const Fields& j) {
  const Fields o = j.at("original");
  JobResult r;
  r.setting = o.text("setting");
  r.scenario = o.text("scenario");
  r.run = static_cast<unsigned>(o.whole("run"));
  r.seed = o.whole("seed");
  r.kind = j.text("kind");
  r.original_vertices = o.number("vertices");
  r.original_edges = o.number("edges");
  r.original_length = o.number("mean_length");
  r.original_connectivity = o.number("connectivity");
  if (r.kind == "original") {
    r.vertices = r.original_vertices, r.edges = r.original_edges, r.connectivity = r.original_connectivity;
    r.answered = o.number("answered_share"), r.query_seconds = o.number("mean_query_seconds");
    r.sparsify_seconds = j.number("generate_seconds"), r.collision_checks = j.number("generate_collision_checks");
    return r;
  }
  const Fields p = j.at("parameters");
  if (r.kind == "rsec" || r.kind == "hybrid") r.heuristic = p.text("heuristic"), r.drift = p.number("drift");
  if (r.kind == "spanner") r.k = p.number("k");
  if (r.kind == "hybrid") r.k = p.number("spanner_k");
  if (r.kind == "spars2") r.delta = p.number("sparse_delta");
  const Fields e = j.at("evaluation");
  const Fields c = j.at("comparison");
  r.vertices = e.number("vertices"), r.edges = e.number("edges"), r.answered = e.number("answered_share");
  r.connectivity = e.number("connectivity"), r.query_seconds = e.number("mean_query_seconds");
  r.compression = c.number("compression"), r.degradation = c.number("path_degradation");
  r.mean_ratio = c.number("mean_query_ratio"), r.worst_ratio = c.number("worst_query_ratio");
  r.sparsify_seconds = j.number("sparsify_seconds"), r.collision_checks = j.number("collision_checks");
  return r;
}

}  // namespace

std::pair<nlohmann::json, JobResult> readJobFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open job file");
  json j = json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError(path, "", "not a JSON object (truncated?)");
  JobResult r = flatten(Fields(path, j));
  j.erase("lengths");  // per-query data stays in the job file
  return {std::move(j), std::move(r)};
}

BatchResults readRows(const std::string& out) {
  BatchResults results;
  if (!fs::exists(out)) return results;
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.path().extension() == ".json" && e.path().parent_path().filename() == "jobs") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    try {
      results.rows.push_back(readJobFile(f.string()));
    } catch (const InputError& e) {
      results.skipped.push_back(e.what());
    }
  }
  return results;
}

std::string seriesOf(const JobResult& r) {
  if (r.kind == "rsec") return "RSEC " + r.heuristic;
  if (r.kind == "hybrid") return "hybrid k=" + std::to_string(static_cast<int>(r.k)) + " " + r.heuristic;
  if (r.kind == "spanner") return "SPANNER";
  if (r.kind == "spars2") return "SPARS2";
  return r.kind;
}

double sweepOf(const JobResult& r) {
  if (r.kind == "rsec" || r.kind == "hybrid") return r.drift;
  if (r.kind == "spanner") return r.k;
  return r.delta;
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
