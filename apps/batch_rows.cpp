#include "batch_rows.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "rsec/core/settings_error.h"
#include "rsec/io/errors.h"
#include "rsec/io/read_file.h"
#include "sparsifiers.h"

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
  [[noreturn]] void fail(const char* key, const std::string& what) const { throw InputError(file_, prefix_ + key, what); }

 private:
  const std::string& file_;
  const json& j_;
  std::string prefix_;
};

Method methodOf(const Fields& j, const std::string& kind) {
  try {
    return parseMethod(kind);
  } catch (const SettingsError& e) {
    j.fail("kind", e.what());
  }
}

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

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
  const Method m = methodOf(j, r.kind);
  if (contracts(m)) {
    r.heuristic = p.text("heuristic"), r.drift = p.number("drift");
    if (p.has("max_stretch")) r.max_stretch = p.number("max_stretch");
  }
  if (m == Method::Spanner) r.k = p.number("k");
  if (m == Method::Hybrid) r.k = p.number("spanner_k");
  if (m == Method::Relaxed) r.relax = p.number("relax"), r.relax_stretch = p.number("relax_stretch");
  if (m == Method::Spars2) r.delta = p.number("sparse_delta");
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
  json j = json::parse(readFile(path), nullptr, false);  // readFile refuses a FIFO or device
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
  if (r.kind == "original") return r.kind;
  const Method m = parseMethod(r.kind);
  const std::string guard = r.max_stretch > 0 ? " guard " + number(r.max_stretch) : "";
  switch (m) {
    case Method::Rsec: return "RSEC " + r.heuristic + guard;
    case Method::Spanner: return "SPANNER";
    case Method::GreedySpanner: return "greedy spanner";
    case Method::Hybrid: return "hybrid k=" + number(r.k) + " " + r.heuristic + guard;
    case Method::Relaxed: return "relaxed n=" + number(r.relax) + " s=" + number(r.relax_stretch) + " " + r.heuristic + guard;
    case Method::Spars2: return "SPARS2";
  }
  return r.kind;
}

double sweepOf(const JobResult& r) {
  if (r.kind == "original") return 0;
  const Method m = parseMethod(r.kind);
  if (contracts(m)) return r.drift;
  return m == Method::Spars2 ? r.delta : r.k;
}

bool isPaperRsec(const JobResult& r) { return r.kind == "rsec" && r.max_stretch == 0; }

std::vector<std::string> settingsOf(const BatchRows& rows) {
  std::set<std::string> names;
  for (const auto& [_, r] : rows) names.insert(r.setting);
  std::vector<std::string> ordered(names.begin(), names.end());
  const auto rank = [](const std::string& s) { return s == "normal" ? 0 : s == "dense" ? 1 : 2; };
  std::stable_sort(ordered.begin(), ordered.end(), [&](const auto& a, const auto& b) { return rank(a) < rank(b); });
  return ordered;
}

}  // namespace rsec::app
