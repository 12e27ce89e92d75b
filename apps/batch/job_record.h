#pragma once
// A batch job's result, as its JSON file under OUT/SETTING/jobs/ records it
// (docs/FORMAT.md, "Batch outputs"): written by the runner, read back by the
// tables, the CSV and the plots, both through JobRecord's own to and from
// JSON. Reading is strict: a missing or mistyped key is an InputError naming
// the file and the key.
#include <nlohmann/json.hpp>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "batch/batch_methods.h"
#include "rsec/core/evaluation/evaluation.h"

namespace rsec::app {

// The run's original roadmap, as every job file of the run repeats it.
struct OriginalRecord {
  std::string scenario, setting;
  unsigned run = 0;
  std::uint64_t seed = 0;
  nlohmann::json prm;  // the PRM* settings (toJson(PrmSettings))
  std::size_t vertices = 0, edges = 0;
  double mean_length = 0, answered_share = 0, connectivity = 0, mean_query_seconds = 0;
};

struct JobRecord {
  std::string id;
  OriginalRecord original;
  double seconds = 0;  // the whole job's
  // The run's original job (method empty): how the roadmap was built, and
  // each query's length on it.
  double generate_seconds = 0;
  std::uint64_t generate_collision_checks = 0, generate_distance_queries = 0;
  std::vector<std::optional<double>> lengths;
  // A sparsifying job.
  const Method* method = nullptr;
  std::optional<Settings> settings;                       // read back from `parameters`
  nlohmann::json parameters = nlohmann::json::object();   // as the method records them, with its facts
  // The method's figures: {"stats": {attempts, contractions, ...}} (files before it: the figures themselves).
  nlohmann::json counters = nlohmann::json::object();
  std::uint64_t collision_checks = 0, distance_queries = 0;
  double sparsify_seconds = 0;
  RoadmapEvaluation evaluation;  // without per-query lengths
  Comparison comparison;  // under the joined protocol, the paper tables' until told otherwise
  std::map<QueryProtocol, Comparison> by_protocol;  // every protocol's, without per-query figures
  std::optional<Comparison> simplified;  // batch --simplify: the paths simplified by OMPL's PathSimplifier

  bool original_job() const { return method == nullptr; }
  // The paper's RSEC point (batch_methods.h), else nothing.
  std::optional<PaperRsecPoint> paperRsec() const;
  // Its curve and its place along it (tables and plots); "original" and 0 for an original job.
  std::string series() const;
  double along() const;
};

nlohmann::json toJson(const JobRecord& r);
// `file` is named in errors.
JobRecord jobRecordFromJson(const nlohmann::json& j, const std::string& file);
// The record's comparison under `protocol` in place of the joined one; an
// InputError naming the file when it has none (written before protocols were recorded).
void showProtocol(JobRecord& r, QueryProtocol protocol, const std::string& file);

using BatchRows = std::vector<std::pair<nlohmann::json, JobRecord>>;  // a job file's JSON (without lengths), its record

// One job file: InputError naming the file and the key when it is
// unreadable, truncated or lacks a key the tables need.
std::pair<nlohmann::json, JobRecord> readJobFile(const std::string& path);

struct BatchResults {
  BatchRows rows;
  std::vector<std::string> skipped;  // the job files that could not be read, and why
};
// Every job file under `out`, in file-name order.
BatchResults readRows(const std::string& out, QueryProtocol protocol = QueryProtocol::Joined);

// The settings present, in the paper's order: normal, dense, then the others by name.
std::vector<std::string> settingsOf(const BatchRows& rows);

// Averages of a figure over the runs of each group.
struct Mean {
  double sum = 0;
  int n = 0;
  void add(double v) { sum += v, ++n; }
  double get() const { return n ? sum / n : 0; }
};

}  // namespace rsec::app
