#include "batch/job_record.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "common/json_records.h"
#include "rsec/core/base/settings_error.h"
#include "rsec/io/errors.h"
#include "rsec/io/read_file.h"

namespace rsec::app {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json toJson(const OriginalRecord& o) {
  return {{"scenario", o.scenario},
          {"setting", o.setting},
          {"run", o.run},
          {"seed", o.seed},
          {"prm", o.prm},
          {"vertices", o.vertices},
          {"edges", o.edges},
          {"mean_length", o.mean_length},
          {"answered_share", o.answered_share},
          {"connectivity", o.connectivity},
          {"mean_query_seconds", o.mean_query_seconds}};
}

OriginalRecord originalFromJson(const JsonFields& o) {
  OriginalRecord r;
  r.setting = o.text("setting"), r.scenario = o.text("scenario");
  r.run = static_cast<unsigned>(o.whole("run")), r.seed = o.whole("seed");
  if (o.has("prm")) r.prm = o.raw("prm");
  r.vertices = o.whole("vertices"), r.edges = o.whole("edges");
  r.mean_length = o.number("mean_length"), r.connectivity = o.number("connectivity");
  if (o.has("answered_share")) r.answered_share = o.number("answered_share");
  if (o.has("mean_query_seconds")) r.mean_query_seconds = o.number("mean_query_seconds");
  return r;
}

}  // namespace

std::optional<PaperRsecPoint> JobRecord::paperRsec() const {
  return settings ? paperRsecPoint(*settings) : std::nullopt;
}

std::string JobRecord::series() const { return method ? seriesOf(*settings) : "original"; }
double JobRecord::along() const { return method ? alongOf(*settings) : 0.0; }

json toJson(const JobRecord& r) {
  json j{{"id", r.id}, {"original", toJson(r.original)}, {"seconds", r.seconds}};
  if (r.original_job()) {
    j["kind"] = "original";
    j["generate_seconds"] = r.generate_seconds;
    j["generate_collision_checks"] = r.generate_collision_checks;
    j["generate_distance_queries"] = r.generate_distance_queries;
    json lengths = json::array();
    for (const auto& l : r.lengths) lengths.push_back(l ? json(*l) : json(nullptr));
    j["lengths"] = lengths;
    return j;
  }
  j["kind"] = r.method->name();
  j["parameters"] = r.parameters;
  j["collision_checks"] = r.collision_checks;
  j["distance_queries"] = r.distance_queries;
  j.update(r.counters);
  j["sparsify_seconds"] = r.sparsify_seconds;
  j["evaluation"] = toJson(r.evaluation);
  j["comparison"] = toJson(r.comparison);
  if (!r.by_protocol.empty()) {
    json by = json::object();
    for (const auto& [protocol, c] : r.by_protocol) {
      by[toString(protocol)] = toJson(c);
      by[toString(protocol)].erase("queries");  // the joined ones are in comparison
    }
    j["by_protocol"] = by;
  }
  if (r.simplified) j["simplified_comparison"] = toJson(*r.simplified);
  return j;
}

JobRecord jobRecordFromJson(const json& j, const std::string& file) {
  const JsonFields f(file, j);
  JobRecord r;
  r.id = j.value("id", std::string());
  r.original = originalFromJson(f.at("original"));
  if (f.has("seconds")) r.seconds = f.number("seconds");
  const std::string kind = f.text("kind");
  if (kind == "original") {
    r.generate_seconds = f.number("generate_seconds");
    r.generate_collision_checks = f.whole("generate_collision_checks");
    if (f.has("generate_distance_queries")) r.generate_distance_queries = f.whole("generate_distance_queries");
    return r;
  }
  try {
    r.method = &methodNamed(kind);
    f.at("parameters");  // an object
    r.parameters = j.at("parameters");
    r.settings = r.method->fromJson(r.parameters);
  } catch (const SettingsError& e) {
    f.fail(r.method ? "parameters" : "kind", e.what());
  }
  r.collision_checks = f.whole("collision_checks");
  if (f.has("distance_queries")) r.distance_queries = f.whole("distance_queries");
  r.sparsify_seconds = f.number("sparsify_seconds");
  static const std::set<std::string> kNotCounters{"id",         "original", "seconds",          "kind",
                                                  "parameters", "collision_checks", "distance_queries",
                                                  "sparsify_seconds", "evaluation", "comparison",
                                                  "simplified_comparison", "by_protocol"};
  for (const auto& [key, value] : j.items())
    if (!kNotCounters.contains(key)) r.counters[key] = value;
  r.evaluation = evaluationFromJson(f.at("evaluation"));
  r.comparison = comparisonFromJson(f.at("comparison"));
  if (f.has("simplified_comparison")) r.simplified = comparisonFromJson(f.at("simplified_comparison"));
  if (f.has("by_protocol"))
    for (const QueryProtocol p : {QueryProtocol::Joined, QueryProtocol::Graph, QueryProtocol::Vertices}) {
      const std::string name = toString(p);
      if (f.at("by_protocol").has(name.c_str())) r.by_protocol[p] = comparisonFromJson(f.at("by_protocol").at(name.c_str()));
    }
  return r;
}

void showProtocol(JobRecord& r, QueryProtocol protocol, const std::string& file) {
  if (protocol == QueryProtocol::Joined || r.original_job()) return;
  const auto it = r.by_protocol.find(protocol);
  if (it == r.by_protocol.end())
    throw InputError(file, "by_protocol", "no figures under the " + toString(protocol) +
                                              " protocol (a job file of an older rsec): rerun its job");
  r.comparison = it->second;
}

std::pair<json, JobRecord> readJobFile(const std::string& path) {
  json j = json::parse(readFile(path), nullptr, false);  // readFile refuses a FIFO or device
  if (j.is_discarded() || !j.is_object()) throw InputError(path, "", "not a JSON object (truncated?)");
  JobRecord r = jobRecordFromJson(j, path);
  j.erase("lengths");  // per-query data stays in the job file
  return {std::move(j), std::move(r)};
}

BatchResults readRows(const std::string& out, QueryProtocol protocol) {
  BatchResults results;
  if (!fs::exists(out)) return results;
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.path().extension() == ".json" && e.path().parent_path().filename() == "jobs") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    try {
      auto row = readJobFile(f.string());
      showProtocol(row.second, protocol, f.string());
      results.rows.push_back(std::move(row));
    } catch (const InputError& e) {
      results.skipped.push_back(e.what());
    }
  }
  return results;
}

std::vector<std::string> settingsOf(const BatchRows& rows) {
  std::set<std::string> names;
  for (const auto& [_, r] : rows) names.insert(r.original.setting);
  std::vector<std::string> ordered(names.begin(), names.end());
  const auto rank = [](const std::string& s) { return s == "normal" ? 0 : s == "dense" ? 1 : 2; };
  std::stable_sort(ordered.begin(), ordered.end(), [&](const auto& a, const auto& b) { return rank(a) < rank(b); });
  return ordered;
}

}  // namespace rsec::app
