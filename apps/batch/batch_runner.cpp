#include "batch/batch_runner.h"

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <thread>

#include "batch/job_record.h"
#include "common/console.h"
#include "common/json_records.h"
#include "batch/shared_roadmap.h"
#include "common/roadmap_files.h"
#include "rsec/core/evaluation.h"
#include "rsec/core/prm_star.h"
#include "rsec/core/stopwatch.h"
#include "rsec/io/atomic_file.h"
#include "rsec/io/errors.h"
#include "rsec/io/roadmap_h5.h"
#include "rsec/io/scenario_file.h"
#include "rsec/parallel/tbb_executor.h"

namespace rsec::app {

namespace fs = std::filesystem;

namespace {

const TbbExecutor kExecutor;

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

}  // namespace

struct LoadedRun {
  LoadedRun(const BatchRun* r, Scenario s) : run(r), scenario(std::move(s)) {}
  const BatchRun* run;
  Scenario scenario;
  Roadmap original;
  PrmStats generated;  // zero when the roadmap came from the cache
  std::vector<Query> queries;
  std::vector<State> samples;
  RoadmapEvaluation base;
  OriginalRecord original_record;
};

BatchRunner::BatchRunner(BatchSettings settings) : settings_(std::move(settings)), plan_(planBatch(settings_)) {
  settings_.validate();
}

BatchRunner::~BatchRunner() = default;
HeldRun::HeldRun() = default;
HeldRun::~HeldRun() = default;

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
      const Stopwatch clock;
      for (int i = 0; i < 2000; ++i) s.world->isValid(s.space.sampleUniform(rng));
      rate = 2000 / clock.seconds() * kExecutor.concurrency();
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
    if (!todo[r].empty()) runJobsOf(*loadRun(plan_[r], &progress), todo[r], done, total, progress);
  progress.finish();
  return done;
}

void BatchRunner::runJob(JobRef ref, HeldRun& cache) const {
  auto& context = cache.context_;
  if (!context || context->run != &plan_[ref.run]) {
    context.reset();  // one run's roadmap in memory at a time
    context = loadRun(plan_[ref.run], nullptr);
  }
  runJob(*context, job(ref), nullptr);
}

std::unique_ptr<LoadedRun> BatchRunner::loadRun(const BatchRun& run, ProgressPrinter* progress) const {
  auto c = std::make_unique<LoadedRun>(&run, loadScenario(run.scenario));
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
  c->original_record = {run.label,
                        settingName(settings_),
                        run.run,
                        run.seed,
                        toJson(prm),
                        c->original.vertexCount(),
                        c->original.edgeCount(),
                        answered ? mean_length / static_cast<double>(answered) : 0.0,
                        c->base.answered_share,
                        c->base.connectivity,
                        c->base.mean_query_seconds};
  return c;
}

void BatchRunner::runJob(const LoadedRun& c, const Job& job, ProgressPrinter* progress) const {
  const Stopwatch clock;
  JobRecord r;
  r.id = job.id();
  r.original = c.original_record;
  if (job.original()) {
    r.generate_seconds = c.generated.seconds;
    r.generate_collision_checks = c.generated.collision_checks;
    r.generate_distance_queries = c.generated.distance_queries;
    r.lengths = c.base.lengths;
  } else {
    const Method& m = *job.method;
    const Sparsified sparse = m.run(*job.settings, c.original,
                                    {c.scenario, kExecutor, innerProgress(settings_, progress, r.id)});
    r.method = &m;
    r.settings = job.settings;
    r.parameters = m.toJson(*job.settings);
    r.parameters.update(sparse.facts);
    r.counters = sparse.counters;
    r.collision_checks = sparse.collision_checks, r.distance_queries = sparse.distance_queries;
    r.sparsify_seconds = sparse.seconds;
    r.evaluation = evaluateRoadmap(c.scenario, sparse.roadmap, c.queries, c.samples, kExecutor, settings_.certificates);
    r.comparison = compare(c.base, r.evaluation);
  }
  r.seconds = clock.seconds();
  writeFileAtomically(jobsDir() + "/" + r.id + ".json", toJson(r).dump() + "\n");
}

void BatchRunner::runJobsOf(const LoadedRun& context, const std::vector<const Job*>& todo, std::size_t& done,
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
