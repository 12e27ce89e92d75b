#pragma once
// The batch's finished jobs, read back from OUT/*/jobs/*.json and flattened
// into one row each: what the tables, the CSV and the plots are built from.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace rsec::app {

// One finished job, flattened.
struct JobResult {
  std::string setting, scenario, kind, heuristic;
  unsigned run = 0;
  std::uint64_t seed = 0;
  double drift = 0, k = 0, delta = 0;  // contracting methods: drift; spanner and hybrid: k; spars2: sparse delta
  double relax = 0, relax_stretch = 0;  // relaxed
  double max_stretch = 0;               // contracting methods with the stretch guard (0: none)
  double vertices = 0, edges = 0, compression = 1, degradation = 1, mean_ratio = 1, worst_ratio = 1;
  double answered = 0, connectivity = 0, query_seconds = 0, sparsify_seconds = 0, collision_checks = 0;
  double original_vertices = 0, original_edges = 0, original_length = 0, original_connectivity = 0;
};

// A sparsifying job's method as a curve of the plots and a row of the
// methods table ("RSEC deg_sum", "SPANNER", "hybrid k=2 deg_sum",
// "relaxed n=2 s=1.5 deg_sum", "SPARS2", each with " guard T" when the
// stretch guard ran), and its place along that curve (drift, k or sparse delta).
std::string seriesOf(const JobResult& r);
double sweepOf(const JobResult& r);
// The paper's RSEC (no stretch guard), the one Table I and its figures show.
bool isPaperRsec(const JobResult& r);

using BatchRows = std::vector<std::pair<nlohmann::json, JobResult>>;  // the job's JSON (without lengths) and its result

// One job file, strictly: InputError naming the file and the key when it is
// unreadable, truncated or lacks a key the tables need.
std::pair<nlohmann::json, JobResult> readJobFile(const std::string& path);

struct BatchResults {
  BatchRows rows;
  std::vector<std::string> skipped;  // the job files that could not be read, and why
};
// Every job file under `out`, in file-name order.
BatchResults readRows(const std::string& out);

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
