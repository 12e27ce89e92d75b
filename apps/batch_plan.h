#pragma once
// The batch experiment (paper, Section IV) as a list of jobs. A run is one
// (scenario, seed): its PRM* roadmap (cached as HDF5), the evaluation of that
// roadmap on the run's queries, then one job per RSEC (heuristic, drift), per
// SPANNER k and, when asked for, per hybrid or relaxed (heuristic, drift) and
// per SPARS2 sparse delta, each sparsifying and evaluating against the run's
// original.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rsec/core/certificates.h"
#include "sparsifiers.h"

namespace rsec::app {

// --shard I/N: this process runs part I of N of the job list (Slurm job arrays).
struct Shard {
  unsigned index = 0, count = 1;
};
Shard parseShard(const std::string& text);  // "I/N" with I < N; SettingsError otherwise

struct BatchSettings {
  std::vector<std::string> scenarios{"easy", "cubicles", "bugtrap", "alpha"};
  std::string setting = "normal";  // normal, dense, quick: vertices, k and defaults below
  std::optional<std::size_t> vertices;
  std::optional<unsigned> k;
  unsigned runs = 5;
  std::uint64_t seed = 1;  // run r uses seed + r
  std::vector<double> drifts{0.01, 0.02, 0.04, 0.08, 0.16};  // the paper's Table I
  std::vector<std::string> heuristics{"deg_sum"};
  std::vector<unsigned> spanner_k{1, 2, 3, 4, 6, 8, 12, 16, 24};
  // Which methods run: rsec and spanner (the paper's), hybrid (spanner with
  // hybrid_k, then RSEC at every drift and heuristic), relaxed (RSEC with
  // relax and relax_stretch at every drift and heuristic), spars2 (OMPL's
  // SPARStwo at every sparse delta). max_stretch guards every contracting one.
  std::vector<std::string> methods{"rsec", "spanner"};
  unsigned hybrid_k = 2;
  std::size_t relax = 2;
  double relax_stretch = 1.5;
  std::optional<double> max_stretch;
  std::vector<double> spars2_deltas{0.25, 0.15};
  unsigned spars2_max_failures = 1000;
  std::optional<double> spars2_max_seconds;  // a cap: the roadmap then depends on timing
  std::size_t queries = 150, connectivity = 1000;
  std::string out = "batch";
  unsigned jobs = 1;  // jobs run at once; each also uses TBB inside
  CertificateMode certificates = CertificateMode::Auto;
  Shard shard;
  double rank_timeout = 60;  // seconds of silence after which MPI rank 0 counts a rank as dead

  // Applies the --quick setting's smaller defaults (1,000 vertices, 2 runs, 30 queries).
  void applyQuick();
  void validate() const;  // throws SettingsError naming the option
  bool runsMethod(Method m) const {
    return std::find(methods.begin(), methods.end(), toString(m)) != methods.end();
  }
};

// The methods a batch can run: every one but greedy_spanner (whose stretch
// sweep the batch has no option for).
std::vector<std::string> batchMethodNames();

struct Job {
  std::optional<Method> method{};  // nothing: the run's original roadmap, built and evaluated
  std::string scenario{};         // the run's label
  unsigned run = 0;
  std::uint64_t seed = 0;
  std::string heuristic{};  // contracting methods
  double drift = 0;       // contracting methods
  unsigned k = 0;         // spanner, hybrid
  double delta = 0;       // spars2: sparse delta
  std::size_t relax = 0;  // relaxed
  double relax_stretch = 0;
  std::optional<double> max_stretch{};  // contracting methods
  bool original() const { return !method; }
  std::string id() const;  // unique, also the file name of its result
};

struct BatchRun {
  std::string scenario;  // as the user gave it: a built-in name or a .cfg path
  std::string label;     // its name (the cfg's `name`, or its stem), unique in the batch: names jobs and files
  unsigned run;
  std::uint64_t seed;
  std::vector<Job> jobs;  // jobs[0] is the run's Original job
};

// Where a job sits in the plan: plan[run].jobs[job].
struct JobRef {
  std::size_t run, job;
  bool operator==(const JobRef&) const = default;
};

// A job's estimated cost in collision checks, the --dry-run model (~40 checks
// per motion, candidate edges ~0.8·N·k; an RSEC job costs (2 + k/40) PRM*
// builds: measured on cubicles as 2.7-3.6 at k = 28 and 4.7 at k = 110). It
// does not depend on the machine, so every process ranks and splits alike.
double estimatedChecks(const Job& job, const BatchSettings& s);

// Every job of the plan, in plan order.
std::vector<JobRef> allJobs(const std::vector<BatchRun>& plan);
// The jobs of `shard`, in plan order: the whole list (done or not, so that
// shards started at different times agree) split by estimated cost, largest
// first, each to the least loaded shard.
std::vector<JobRef> shardJobs(const std::vector<BatchRun>& plan, const BatchSettings& s);

// Reads each scenario's name from its .cfg (InputError when it cannot).
std::vector<BatchRun> planBatch(const BatchSettings& s);
std::string settingName(const BatchSettings& s);  // e.g. "normal" or "n2000-k40"

}  // namespace rsec::app
