// rsec batch: the paper's experiment as one resumable batch.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>

#include "batch/batch_mpi.h"
#include "batch/batch_report.h"
#include "batch/batch_runner.h"
#include "common/commands.h"
#include "common/console.h"
#include "rsec/core/prm/prm_star.h"
#include "rsec/core/base/stopwatch.h"

namespace rsec::app {

namespace {

struct Options {
  BatchSettings batch;
  bool quick = false, dry_run = false, report_only = false;
  bool runs_given = false, queries_given = false, connectivity_given = false;  // on the command line
  std::optional<double> table2_drift;
  std::string shard;
};

// The largest RSEC drift bound the batch sweeps.
double largestDrift(const BatchSettings& b) {
  double largest = 0;
  for (const Axis& a : batchMethod(methodNamed("rsec")).sweep)
    if (a.param == "drift")
      for (const auto& v : b.valuesOf(a)) largest = std::max(largest, std::strtod(v.c_str(), nullptr));
  return largest;
}

std::string methodsHelp() {
  std::string help = "Methods to run, each over its sweep (a method without one runs at its defaults):";
  for (const Method& m : methods()) {
    std::string axes;
    for (const Axis& a : batchMethod(m).sweep) axes += (axes.empty() ? "" : ", ") + ("--" + a.option);
    help += " " + m.name() + " (" + m.summary() + (axes.empty() ? "" : "; " + axes) + ");";
  }
  help.back() = '.';
  return help;
}

// One option per sweep option of any method (--drifts serves every
// contracting method): comma-separated values of the axis's parameter.
void addSweepOptions(CLI::App& cmd, BatchSettings& b) {
  std::vector<std::string> order;
  std::map<std::string, std::pair<const Axis*, std::vector<std::string>>> by_option;  // -> axis, methods
  for (const Method& m : methods())
    for (const Axis& a : batchMethod(m).sweep) {
      if (!by_option.contains(a.option)) order.push_back(a.option), by_option[a.option].first = &a;
      by_option[a.option].second.push_back(m.name());
    }
  for (const auto& option : order) {
    const auto& [axis, users] = by_option[option];
    std::string values, who;
    for (const auto& v : axis->values) values += (values.empty() ? "" : ",") + v;
    for (const auto& u : users) who += (who.empty() ? "" : ", ") + u;
    cmd.add_option_function<std::vector<std::string>>(
           "--" + option, [&b, option](const std::vector<std::string>& v) { b.sweeps[option] = v; },
           axis->help + " [" + who + "; default: " + (values.empty() ? "none" : values) + "]")
        ->delimiter(',');
  }
}

// How the jobs used the cores: busy core-seconds / (wall x cores).
std::string utilisationText(const BatchRunStats& st) {
  if (st.jobs == 0) return "";
  char text[96];
  std::snprintf(text, sizeof text, ", core utilisation %.0f %% (%.0f core-seconds in %.0f s on %d cores)",
                100 * st.utilisation(), st.cpu_seconds, st.seconds, st.cores);
  return text;
}

int report(const Options& o, const BatchRunStats& ran, const Stopwatch& clock) {
  const double drift = o.table2_drift.value_or(largestDrift(o.batch));
  const ReportFiles report = writeBatchReport(o.batch.out, drift, o.batch.protocol);
  std::printf("batch %s: %zu jobs run, %zu results in %s (tables.md, */results.csv%s), %zu job files skipped, %s%s\n",
              o.report_only ? "report" : settingName(o.batch).c_str(), ran.jobs, report.rows, o.batch.out.c_str(),
              report.plotted ? ", plots/" : "", report.skipped, formatSeconds(clock.seconds()).c_str(),
              utilisationText(ran).c_str());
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
  const Stopwatch clock;
  BatchRunner runner(o.batch);
  if (o.dry_run) {
    runner.dryRun();
    return 0;
  }
  if (!o.report_only && launchedByMpi())
    return runBatchMpi(runner, [&](std::size_t ran) { return report(o, BatchRunStats{ran}, clock); });
  const BatchRunStats ran = o.report_only ? BatchRunStats{} : runner.run();
  // A shard reports its own jobs; the tables wait for --report-only after the last.
  if (o.batch.shard.count != 1) {
    std::printf("batch %s shard %u/%u: %zu jobs run in %s%s; when every shard is done: rsec batch --report-only\n",
                settingName(o.batch).c_str(), o.batch.shard.index, o.batch.shard.count, ran.jobs,
                formatSeconds(clock.seconds()).c_str(), utilisationText(ran).c_str());
    return 0;
  }
  return report(o, ran, clock);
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
  cmd->add_option("--scenarios", b.scenarios,
                  "Scenarios (built-in names or .cfg paths; a robot's, such as panda_shelf, runs the methods of joint "
                  "space: rsec, relaxed, spanner, greedy_spanner)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--setting", b.setting, "normal (5,000 vertices), dense (20,000 vertices, ~1.2M edges) or quick")
      ->capture_default_str()
      ->check(CLI::IsMember(PrmSettings::presetNames()));
  cmd->add_flag("--quick", o->quick, "Small and fast: 1,000 vertices, 2 runs, 30 queries, 200 connectivity samples");
  auto* generator = cmd->add_option_function<std::string>(
      "--generator", [&b](const std::string& v) { b.generator = parseGenerator(v); },
      "Who builds the original roadmaps: rsec (rsec's parallel k-nearest PRM*, the setting's k) or ompl (OMPL's "
      "own og::PRMstar, growing and expanding, as the paper's roadmaps were made; with the dense setting's k, "
      "og::PRM with that k), as in rsec generate. The setting's name then ends in -ompl, in the output and the "
      "tables");
  refuseRenamedValue(*generator, "knn", "rsec");
  generator->check(CLI::IsMember(generatorNames()))->default_str("rsec");
  cmd->add_flag("--simplify", b.simplify,
                "Also compare the paths as a user runs them (as evaluate --simplify): each query's path in the "
                "original and in every sparse roadmap simplified by OMPL's PathSimplifier with the same seed; job "
                "files gain simplified_comparison, results.csv its columns and tables.md a table. The raw ratio "
                "(the paper's) stays in every table");
  cmd->add_flag("--profiles", b.profiles,
                "Each contracting job also writes where its attempts went (as sparsify --profile) to "
                "OUT/SETTING/profiles/JOB.json");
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
  cmd->add_option_function<std::vector<std::string>>(
         "--methods",
         [&b](const std::vector<std::string>& names) {
           b.methods.clear();
           for (const auto& n : names) b.methods.push_back(&methodNamed(n));
         },
         methodsHelp())
      ->delimiter(',')
      ->default_str("rsec,spanner")
      ->check(CLI::IsMember(methodNames()));
  addSweepOptions(*cmd, b);
  cmd->add_option("--queries", b.queries, "Query pairs per run")
      ->check(wholeNumber())
      ->capture_default_str();
  cmd->add_option("--connectivity", b.connectivity, "Connectivity samples per run")
      ->check(wholeNumber())
      ->capture_default_str();
  cmd->add_option_function<std::string>(
         "--protocol", [&b](const std::string& v) { b.protocol = parseQueryProtocol(v); },
         "Whose path lengths the tables and plots show (every job records all three; --report-only redraws under "
         "another): joined (random valid states joined as OMPL's PRM joins them, the joins counted: what planning "
         "with the roadmap gives), graph (the same queries counted inside the graph, first roadmap vertex to last) "
         "or vertices (pairs of random original vertices, each answered from the vertex it was contracted into, "
         "counted inside the graph). Another protocol's tables are tables-NAME.md and plots-NAME/")
      ->check(CLI::IsMember(queryProtocolNames()))
      ->default_str("joined");
  cmd->add_option("--table2-drift", o->table2_drift, "Drift bound of RSEC in Table II (default: the largest)");
  cmd->add_option("--out,-o", b.out, "Output directory")->capture_default_str();
  cmd->add_option_function<std::string>(
         "--jobs,-j",
         [&b](const std::string& v) {
           b.jobs = v == "auto" ? 0u : static_cast<unsigned>(std::stoul(v));
           if (v != "auto" && b.jobs == 0) throw CLI::ValidationError("--jobs", "must be auto or at least 1");
         },
         "Jobs run at once: auto (the default) runs one per core, the costliest of a run first, and starts the "
         "next run's while the last jobs of a run end; every job also uses TBB inside, so a lone last job gets "
         "the idle cores")
      ->check(CLI::IsMember({"auto"}) | wholeNumber())
      ->default_str("auto");
  addOmplPhaseOptions(*cmd, b.ompl_phases);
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
