// rsec batch: the paper's experiment as one resumable batch.
#include <algorithm>
#include <cstdio>
#include <memory>

#include "batch_mpi.h"
#include "batch_report.h"
#include "batch_runner.h"
#include "commands.h"
#include "console.h"
#include "rsec/core/prm_star.h"
#include "rsec/core/rsec_settings.h"

namespace rsec::app {

namespace {

struct Options {
  BatchSettings batch;
  bool quick = false, dry_run = false, report_only = false;
  bool runs_given = false, queries_given = false, connectivity_given = false;  // on the command line
  std::optional<double> table2_drift;
  std::string shard;
};

int report(const Options& o, std::size_t ran, std::chrono::steady_clock::time_point t0) {
  const auto& d = o.batch.drifts;
  const double drift = o.table2_drift.value_or(d.empty() ? 0.0 : *std::max_element(d.begin(), d.end()));
  const ReportFiles report = writeBatchReport(o.batch.out, drift);
  std::printf("batch %s: %zu jobs run, %zu results in %s (tables.md, */results.csv%s), %zu job files skipped, %s\n",
              o.report_only ? "report" : settingName(o.batch).c_str(), ran, report.rows, o.batch.out.c_str(),
              report.plotted ? ", plots/" : "", report.skipped,
              formatSeconds(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()).c_str());
  return report.skipped ? 1 : 0;  // the tables lack what was skipped
}

int batch(Options o) {
  if (o.quick) {  // its smaller defaults, except for what the user gave
    const BatchSettings chosen = o.batch;
    o.batch.applyQuick();
    if (o.runs_given) o.batch.runs = chosen.runs;
    if (o.queries_given) o.batch.queries = chosen.queries;
    if (o.connectivity_given) o.batch.connectivity = chosen.connectivity;
  }
  if (!o.shard.empty()) o.batch.shard = parseShard(o.shard);
  const auto t0 = std::chrono::steady_clock::now();
  BatchRunner runner(o.batch);
  if (o.dry_run) {
    runner.dryRun();
    return 0;
  }
  if (!o.report_only && launchedByMpi())
    return runBatchMpi(runner, [&](std::size_t ran) { return report(o, ran, t0); });
  const std::size_t ran = o.report_only ? 0 : runner.run();
  // A shard reports its own jobs; the tables wait for --report-only after the last.
  if (o.batch.shard.count != 1) {
    std::printf("batch %s shard %u/%u: %zu jobs run in %s; when every shard is done: rsec batch --report-only\n",
                settingName(o.batch).c_str(), o.batch.shard.index, o.batch.shard.count, ran,
                formatSeconds(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()).c_str());
    return 0;
  }
  return report(o, ran, t0);
}

}  // namespace

void addBatchCommand(CLI::App& app, Run& run) {
  auto o = std::make_shared<Options>();
  auto& b = o->batch;
  auto* cmd = app.add_subcommand(
      "batch",
      "Run the paper's experiment: per scenario and run, a PRM* roadmap (cached), RSEC for every heuristic and "
      "drift bound, SPANNER for every k (and, with --methods, the hybrid and SPARS2), all evaluated on the run's "
      "queries. Resumable: finished jobs are kept and "
      "skipped on a rerun; Ctrl-C loses at most the jobs in progress. Writes tables.md, results.csv/.jsonl and plots. "
      "Under MPI (mpirun -np N rsec batch ...) rank 0 hands out the jobs to every rank; see docs/CLUSTER.md");
  cmd->add_option("--scenarios", b.scenarios, "Scenarios (built-in names or .cfg paths)")->delimiter(',')->capture_default_str();
  cmd->add_option("--setting", b.setting, "normal (5,000 vertices), dense (20,000 vertices, ~1.2M edges) or quick")
      ->capture_default_str()
      ->check(CLI::IsMember(PrmSettings::presetNames()));
  cmd->add_flag("--quick", o->quick, "Small and fast: 1,000 vertices, 2 runs, 30 queries, 200 connectivity samples");
  cmd->add_option("--vertices", b.vertices, "PRM* vertices (overrides the setting)")
      ->check(wholeNumber());
  cmd->add_option("--k", b.k, "PRM* nearest neighbours (overrides the setting)")
      ->check(wholeNumber());
  cmd->add_option("--runs", b.runs, "Runs per scenario, each with its own seed")
      ->check(wholeNumber())
      ->capture_default_str();
  cmd->add_option("--seed", b.seed, "Seed of run 0; run r uses seed + r")
      ->check(wholeNumber())
      ->capture_default_str();
  cmd->add_option("--drifts", b.drifts,
                  "RSEC drift bounds (share of the workspace diagonal; the paper's tables use "
                  "0.01,0.02,0.04,0.08,0.16, see results/README.md)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--heuristics", b.heuristics, "RSEC edge orders: deg_sum, fifo, compressibility, clearance")
      ->delimiter(',')
      ->capture_default_str()
      ->check(CLI::IsMember(edgeOrderNames()));
  cmd->add_option("--spanner-k", b.spanner_k, "SPANNER k values (stretch 2k-1)")->delimiter(',')->capture_default_str();
  cmd->add_option("--methods", b.methods,
                  "Methods to run: rsec (every heuristic and drift), spanner (every k), hybrid (spanner with "
                  "--hybrid-k, then rsec at every heuristic and drift), relaxed (rsec with --relax and "
                  "--relax-stretch at every heuristic and drift), spars2 (OMPL's SPARStwo at every --spars2-deltas)")
      ->delimiter(',')
      ->capture_default_str()
      ->check(CLI::IsMember(batchMethodNames()));
  cmd->add_option("--hybrid-k", b.hybrid_k, "hybrid: the spanner's k before RSEC")
      ->check(wholeNumber())
      ->capture_default_str();
  cmd->add_option("--relax", b.relax, "relaxed: neighbours a contraction may leave unjoined (see rsec sparsify)")
      ->check(wholeNumber())
      ->capture_default_str();
  cmd->add_option("--relax-stretch", b.relax_stretch,
                  "relaxed: how much longer an unjoined neighbour's path to the new vertex may be (>= 1)")
      ->capture_default_str();
  cmd->add_option("--max-stretch", b.max_stretch,
                  "rsec, hybrid, relaxed: the stretch guard's bound (see rsec sparsify; default: no guard); job ids "
                  "then end in -gT");
  cmd->add_option("--spars2-deltas", b.spars2_deltas,
                  "spars2: sparse delta fractions (visibility range; smaller: more vertices, shorter paths, "
                  "far longer runs)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--spars2-max-failures", b.spars2_max_failures,
                  "spars2: stop after this many samples in a row add nothing")
      ->check(wholeNumber())
      ->capture_default_str();
  cmd->add_option("--spars2-max-seconds", b.spars2_max_seconds,
                  "spars2: also stop after this long (in mazes such as cubicles the failure budget can take hours; "
                  "a roadmap stopped by time depends on the machine, and its job file says so)");
  cmd->add_option("--queries", b.queries, "Query pairs per run")
      ->check(wholeNumber())
      ->capture_default_str();
  cmd->add_option("--connectivity", b.connectivity, "Connectivity samples per run")
      ->check(wholeNumber())
      ->capture_default_str();
  cmd->add_option("--table2-drift", o->table2_drift, "Drift bound of RSEC in Table II (default: the largest)");
  cmd->add_option("--out,-o", b.out, "Output directory")->capture_default_str();
  cmd->add_option("--jobs,-j", b.jobs, "Jobs run at once (each also uses TBB inside); helps on small roadmaps")
      ->check(wholeNumber())
      ->capture_default_str();
  addCertificatesOption(*cmd, b.certificates);
  cmd->add_option("--shard", o->shard,
                  "Run only part I of N of the job list (I/N, 0 <= I < N; e.g. Slurm's $SLURM_ARRAY_TASK_ID/N): "
                  "a fixed split balanced by estimated cost; then --report-only writes the tables");
  cmd->add_option("--rank-timeout", b.rank_timeout,
                  "Seconds without a sign of life after which an MPI rank, or a process building a shared PRM* "
                  "roadmap, counts as dead (its job is lost; the roadmap is built again)")
      ->capture_default_str();
  cmd->add_flag("--dry-run", o->dry_run, "List the jobs, done or to do, and estimate the time");
  cmd->add_flag("--report-only", o->report_only, "Rebuild tables and plots from the finished jobs");
  cmd->callback([&run, o, cmd] {
    o->runs_given = cmd->count("--runs") > 0;
    o->queries_given = cmd->count("--queries") > 0;
    o->connectivity_given = cmd->count("--connectivity") > 0;
    run = [o] { return batch(*o); };
  });
}

}  // namespace rsec::app
