#pragma once
// The batch experiment (paper, Section IV) as a list of jobs. A run is one
// (scenario, seed): its PRM* roadmap (cached as HDF5), the evaluation of that
// roadmap on the run's queries, then one job per point of each method's
// sweep (RSEC: heuristic x drift; SPANNER: k; ...), each sparsifying and
// evaluating against the run's original.
#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/generation.h"
#include "batch/batch_methods.h"
#include "rsec/core/evaluation/evaluation.h"
#include "rsec/core/world/certificates.h"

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
  Generator generator = Generator::Rsec;  // who builds the original roadmaps (--generator rsec|ompl)
  OmplPhases ompl_phases;                 // OMPL's phase budgets (--growth-checks, --expansion-checks)
  unsigned runs = 5;
  std::uint64_t seed = 1;  // run r uses seed + r
  // The methods that run (the paper's: rsec and spanner), each over every
  // combination of its sweep's values (batch_methods.h, Axis).
  std::vector<const Method*> methods{&sparsify::methodNamed("rsec"), &sparsify::methodNamed("spanner")};
  // The values given for a sweep option (its name without "--", e.g.
  // "drifts"); an option not given takes its axis's default values.
  std::map<std::string, std::vector<std::string>> sweeps;
  std::size_t queries = 150, connectivity = 1000;
  std::string out = "batch";
  unsigned jobs = 0;  // jobs run at once (0: auto, one per core); each also uses TBB inside
  CertificateMode certificates = CertificateMode::Auto;
  bool profiles = false;  // each contracting job writes its attempt profile (OUT/SETTING/profiles/JOB.json)
  bool simplify = false;  // also compare the paths simplified by OMPL's PathSimplifier (simplified_comparison)
  // Whose figures the tables and plots show; every job records all three (by_protocol).
  QueryProtocol protocol = QueryProtocol::Joined;
  Shard shard;
  double rank_timeout = 60;  // seconds of silence after which MPI rank 0 counts a rank as dead

  // Applies the --quick setting's smaller defaults (1,000 vertices, 2 runs, 30 queries).
  void applyQuick();
  void validate() const;  // throws SettingsError naming the option
  bool runsMethod(const Method& m) const { return std::ranges::find(methods, &m) != methods.end(); }
  const std::vector<std::string>& valuesOf(const Axis& a) const;  // given, else the axis's default
};

struct Job {
  const Method* method = nullptr;  // nothing: the run's original roadmap, built and evaluated
  std::string scenario{};          // the run's label
  unsigned run = 0;
  std::uint64_t seed = 0;
  std::optional<Settings> settings{};  // the method's: the run's seed and certificates, and its sweep's values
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

// A job's estimated cost in collision checks, the --dry-run model (~8 checks
// per motion, candidate edges ~0.8·N·k, and the method's own model,
// Method::cost). It does not depend on the machine, so every process ranks
// and splits alike.
double estimatedChecks(const Job& job, const BatchSettings& s);

// Every job of the plan, in plan order.
std::vector<JobRef> allJobs(const std::vector<BatchRun>& plan);
// The jobs of `shard`, in plan order: the whole list (done or not, so that
// shards started at different times agree) split by estimated cost, largest
// first, each to the least loaded shard.
std::vector<JobRef> shardJobs(const std::vector<BatchRun>& plan, const BatchSettings& s);

// Reads each scenario's name from its .cfg (InputError when it cannot).
std::vector<BatchRun> planBatch(const BatchSettings& s);
// e.g. "normal", "normal-n2000-k40"; "-ompl" ends the name of roadmaps OMPL built.
std::string settingName(const BatchSettings& s);

}  // namespace rsec::app
