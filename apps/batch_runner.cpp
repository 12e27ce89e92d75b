#include "batch_runner.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <thread>

#include "batch_rows.h"
#include "console.h"
#include "json_records.h"
#include "roadmap_cache.h"
#include "roadmap_files.h"
#include "sparsifiers.h"
#include "rsec/core/evaluation.h"
#include "rsec/core/prm_star.h"
#include "rsec/io/atomic_file.h"
#include "rsec/io/errors.h"
#include "rsec/io/roadmap_h5.h"
#include "rsec/io/scenario_file.h"
#include "rsec/parallel/tbb_executor.h"

namespace rsec::app {

namespace fs = std::filesystem;

namespace {

const TbbExecutor kExecutor;

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

PrmSettings prmSettingsOf(const BatchSettings& b, std::uint64_t seed) {
  PrmSettings p = PrmSettings::preset(b.setting, b.vertices, b.k);
  p.seed = seed;
  p.certificates = b.certificates;
  p.validate();
  return p;
}

// Removes what an interrupted run left: temporary files are never results.
void removeTemporaries(const std::string& dir) {
  if (!fs::exists(dir)) return;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) fs::remove(e.path());
}

// Forwards a job's inner progress (PRM* stages, RSEC contractions) under the
// job's name. Only with one job at a time: concurrent jobs would interleave.
ProgressFn innerProgress(const BatchSettings& b, ProgressPrinter* printer, const std::string& what) {
  if (b.jobs != 1 || !printer) return {};
  return [printer, what](const Progress& p) { (*printer)(Progress{what + " " + p.stage, p.done, p.total, p.detail}); };
}

// A job's method and settings, as `rsec sparsify` would run them.
MethodSettings methodOf(const Job& job, const BatchSettings& b) {
  MethodSettings m;
  m.rsec.drift = job.drift;
  if (!job.heuristic.empty()) m.rsec.heuristic = parseEdgeOrder(job.heuristic);
  m.rsec.seed = m.spanner.seed = job.seed;
  m.rsec.certificates = b.certificates;
  m.spanner.k = job.k;
  m.spars2.sparse_delta = job.delta;
  m.spars2.max_failures = b.spars2_max_failures;
  m.spars2.max_seconds = b.spars2_max_seconds;
  m.spars2.seed = job.seed;
  m.rsec.relax = job.relax;
  m.rsec.relax_stretch = job.relax ? job.relax_stretch : m.rsec.relax_stretch;
  m.rsec.max_stretch = job.max_stretch;
  if (job.original()) throw std::logic_error("an original job sparsifies nothing");
  m.method = *job.method;
  return m;
}

}  // namespace

struct RunContext {
  RunContext(const BatchRun* r, Scenario s) : run(r), scenario(std::move(s)) {}
  const BatchRun* run;
  Scenario scenario;
  Roadmap original;
  PrmStats generated;  // zero when the roadmap came from the cache
  std::vector<Query> queries;
  std::vector<State> samples;
  RoadmapEvaluation base;
  nlohmann::json original_row;
};

BatchRunner::BatchRunner(BatchSettings settings) : settings_(std::move(settings)), plan_(planBatch(settings_)) {
  settings_.validate();
}

BatchRunner::~BatchRunner() = default;
RunCache::RunCache() = default;
RunCache::~RunCache() = default;

std::string BatchRunner::jobsDir() const { return settings_.out + "/" + settingName(settings_) + "/jobs"; }

std::string BatchRunner::roadmapPath(const BatchRun& run) const {
  return settings_.out + "/roadmaps/" + run.label + "-" + settingName(settings_) + "-run" + std::to_string(run.run) +
         ".h5";
}

// A job is done when its file reads back whole: a truncated one is rerun.
bool BatchRunner::finished(const Job& job) const {
  const std::string path = jobsDir() + "/" + job.id() + ".json";
  if (!fs::exists(path)) return false;
  try {
    readJobFile(path);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

void BatchRunner::dryRun() const {
  std::size_t todo = 0, total = 0;
  double estimate = 0;
  std::optional<std::size_t> rated_run;
  double rate = 0;  // collision checks per second on this machine, per scenario
  for (const JobRef ref : shardJobs(plan_, settings_)) {
    const Job& j = job(ref);
    ++total;
    const bool done = finished(j);
    std::printf("%-6s %s\n", done ? "done" : "todo", j.id().c_str());
    if (done) continue;
    ++todo;
    if (rated_run != ref.run) {
      const Scenario s = loadScenario(plan_[ref.run].scenario);
      Rng rng(1);
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; i < 2000; ++i) s.world->isValid(s.space.sampleUniform(rng));
      rate = 2000 / since(t0) * kExecutor.concurrency();
      rated_run = ref.run;
    }
    estimate += estimatedChecks(j, settings_) / rate;
  }
  std::printf("dry run: %zu jobs, %zu to do, estimated %s with threads %d (rough: RSEC time grows with the drift)\n",
              total, todo, formatSeconds(estimate).c_str(), kExecutor.concurrency());
}

void BatchRunner::prepareOutput(bool remove_temporaries) const {
  fs::create_directories(jobsDir());
  fs::create_directories(settings_.out + "/roadmaps");
  if (remove_temporaries) removeTemporaries(settings_.out);
}

std::size_t BatchRunner::run() {
  // Another shard may be writing to the same directory at this moment.
  prepareOutput(settings_.shard.count == 1);
  std::vector<std::vector<const Job*>> todo(plan_.size());
  std::size_t total = 0, done = 0;
  for (const JobRef ref : shardJobs(plan_, settings_))
    if (!finished(job(ref))) todo[ref.run].push_back(&job(ref)), ++total;
  ProgressPrinter progress;
  for (std::size_t r = 0; r < plan_.size(); ++r)
    if (!todo[r].empty()) runOne(*loadRun(plan_[r], &progress), todo[r], done, total, progress);
  progress.finish();
  return done;
}

void BatchRunner::runJob(JobRef ref, RunCache& cache) const {
  auto& context = cache.context_;
  if (!context || context->run != &plan_[ref.run]) {
    context.reset();  // one run's roadmap in memory at a time
    context = loadRun(plan_[ref.run], nullptr);
  }
  runJob(*context, job(ref), nullptr);
}

std::unique_ptr<RunContext> BatchRunner::loadRun(const BatchRun& run, ProgressPrinter* progress) const {
  auto c = std::make_unique<RunContext>(&run, loadScenario(run.scenario));
  const PrmSettings prm = prmSettingsOf(settings_, run.seed);
  const std::string roadmap_path = roadmapPath(run);
  checkOutputTarget(roadmap_path);  // before PRM* spends its time
  const std::string params = toJson(prm).dump();
  const bool built = buildOnce(
      roadmap_path,
      [&] {
        PrmStar builder(c->scenario, prm, kExecutor);
        c->original = builder.build(
            innerProgress(settings_, progress, run.label + " run " + std::to_string(run.run) + " PRM*"));
        c->generated = builder.stats();
        saveRoadmap(roadmap_path, c->original, roadmapInfo(run.scenario, c->scenario, "prm_star", params, run.seed));
      },
      settings_.rank_timeout);
  if (!built) {
    StoredRoadmap stored = loadRoadmap(roadmap_path);
    if (stored.info.scenario_hash != c->scenario.hash || stored.info.parameters != params)
      throw InputError(roadmap_path, "attributes", "cached roadmap does not match this batch (delete it to rebuild)");
    c->original = std::move(stored.roadmap);
  }
  c->queries = drawQueries(c->scenario, settings_.queries, run.seed);
  c->samples = drawConnectivitySamples(c->scenario, settings_.connectivity, run.seed);
  c->base = evaluateRoadmap(c->scenario, c->original, c->queries, c->samples, kExecutor, settings_.certificates);
  double mean_length = 0;
  std::size_t answered = 0;
  for (const auto& l : c->base.lengths)
    if (l) mean_length += *l, ++answered;
  c->original_row = {{"scenario", run.label},
                     {"setting", settingName(settings_)},
                     {"run", run.run},
                     {"seed", run.seed},
                     {"prm", toJson(prm)},
                     {"vertices", c->original.vertexCount()},
                     {"edges", c->original.edgeCount()},
                     {"mean_length", answered ? mean_length / answered : 0.0},
                     {"answered_share", c->base.answered_share},
                     {"connectivity", c->base.connectivity},
                     {"mean_query_seconds", c->base.mean_query_seconds}};
  return c;
}

void BatchRunner::runJob(const RunContext& c, const Job& job, ProgressPrinter* progress) const {
  const auto t0 = std::chrono::steady_clock::now();
  nlohmann::json row{{"id", job.id()}, {"original", c.original_row}};
  if (job.original()) {
    row["kind"] = "original";
    row["generate_seconds"] = c.generated.seconds;
    row["generate_collision_checks"] = c.generated.collision_checks;
    row["generate_distance_queries"] = c.generated.distance_queries;
    nlohmann::json lengths = nlohmann::json::array();
    for (const auto& l : c.base.lengths) lengths.push_back(l ? nlohmann::json(*l) : nlohmann::json(nullptr));
    row["lengths"] = lengths;
  } else {
    const Sparsified sparse =
        sparsifyWith(methodOf(job, settings_), c.scenario, c.original, kExecutor, innerProgress(settings_, progress, job.id()));
    row["kind"] = sparse.parameters["method"];
    row["parameters"] = sparse.parameters;
    row["collision_checks"] = sparse.collisionChecks();
    row["distance_queries"] = sparse.distanceQueries();
    if (sparse.rsec) {
      const RsecStats& st = *sparse.rsec;
      row["attempts"] = st.attempts, row["contractions"] = st.contractions;
      row["relaxed_contractions"] = st.relaxed_contractions, row["unjoined_neighbors"] = st.unjoined_neighbors;
      row["relax_refusals"] = st.relax_refusals, row["stretch_refusals"] = st.stretch_refusals;
    }
    if (sparse.spars2)
      row["spars2_samples"] = sparse.spars2->iterations, row["spars2_stopped_by_time"] = sparse.spars2->stopped_by_time;
    row["sparsify_seconds"] = sparse.seconds;
    const RoadmapEvaluation e = evaluateRoadmap(c.scenario, sparse.roadmap, c.queries, c.samples, kExecutor, settings_.certificates);
    row["evaluation"] = toJson(e);
    row["comparison"] = toJson(compare(c.base, e));
  }
  row["seconds"] = since(t0);
  writeFileAtomically(jobsDir() + "/" + job.id() + ".json", row.dump() + "\n");
}

void BatchRunner::runOne(const RunContext& context, const std::vector<const Job*>& todo, std::size_t& done,
                         std::size_t total, ProgressPrinter& progress) const {
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i; (i = next++) < todo.size();) {
      {
        std::lock_guard lock(mutex);
        progress(Progress{"batch jobs", done, total, "now " + todo[i]->id()});
      }
      runJob(context, *todo[i], &progress);
      std::lock_guard lock(mutex);
      ++done;
    }
  };
  // A failing job stops its worker; the first error is rethrown once all have stopped.
  std::exception_ptr failure;
  const auto guarded = [&] {
    try {
      work();
    } catch (...) {
      std::lock_guard lock(mutex);
      if (!failure) failure = std::current_exception();
      next = todo.size();
    }
  };
  std::vector<std::thread> workers;
  for (unsigned w = 1; w < settings_.jobs; ++w) workers.emplace_back(guarded);
  guarded();
  for (auto& w : workers) w.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace rsec::app
