#include "batch/batch_runner.h"

#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <functional>
#include <map>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <thread>

#include "batch/job_record.h"
#include "common/console.h"
#include "common/generation.h"
#include "common/json_records.h"
#include "batch/shared_roadmap.h"
#include "common/roadmap_files.h"
#include "rsec/core/contraction/attempt_profile.h"
#include "rsec/core/evaluation/evaluation.h"
#include "rsec/core/ompl/path_simplifier.h"
#include "rsec/core/prm/prm_star.h"
#include "rsec/core/base/stopwatch.h"
#include "rsec/io/atomic_file.h"
#include "rsec/io/errors.h"
#include "rsec/io/roadmap_h5.h"
#include "rsec/io/scenario_file.h"
#include "rsec/parallel/tbb_executor.h"

namespace rsec::app {

namespace fs = std::filesystem;

namespace {

const TbbExecutor kExecutor;

// This process's user and system time so far.
double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return seconds(u.ru_utime) + seconds(u.ru_stime);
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
// job's name (the runner passes a printer only with one job at a time).
ProgressFn innerProgress(ProgressPrinter* printer, const std::string& what) {
  if (!printer) return {};
  return [printer, what](const Progress& p) { (*printer)(Progress{what + " " + p.stage, p.done, p.total, p.detail}); };
}

// A stage's progress in a few words, for the batch line of concurrent jobs.
std::string brief(const Progress& p) {
  std::string out = p.stage;
  out += ' ';
  out += std::to_string(p.done);
  if (p.total) out.append("/").append(std::to_string(p.total));
  if (!p.detail.empty()) out.append(", ").append(p.detail);
  return out;
}

}  // namespace

// What every job of a run shares, whatever the scenario's kind; the rest is
// LoadedRunOf<Sc>'s, which runs the jobs.
struct LoadedRun {
  explicit LoadedRun(const BatchRun* r) : run(r) {}
  virtual ~LoadedRun() = default;
  const BatchRun* run;
  struct {
    double seconds = 0;
    std::uint64_t collision_checks = 0, distance_queries = 0;
  } generated;  // zero when the roadmap came from the cache
  RoadmapEvaluation base;
  VertexPairs pairs;  // the Vertices protocol's, drawn from the run's seed
  OriginalRecord original_record;
};

namespace {

template <class Sc>
struct LoadedRunOf final : LoadedRun {
  LoadedRunOf(const BatchRun* r, Sc s) : LoadedRun(r), scenario(std::move(s)), original(scenario.space.metric()) {}
  Sc scenario;
  typename Sc::Roadmap original;
  QueriesOf<Sc> queries;
  std::vector<typename Sc::State> samples;
  BasicPathRefiner<typename Sc::State> refine;  // --simplify: OMPL's PathSimplifier, else none
};

// f(run) with the run of its scenario's kind.
template <class F>
void visit(const LoadedRun& run, F&& f) {
  if (const auto* robot = dynamic_cast<const LoadedRunOf<RobotScenario>*>(&run)) return f(*robot);
  f(dynamic_cast<const LoadedRunOf<Scenario>&>(run));
}

// How many random states this machine checks per second in the scenario, on every core.
template <class Sc>
double checksPerSecond(const Sc& s) {
  Rng rng(1);
  const Stopwatch clock;
  for (int i = 0; i < 2000; ++i) s.world->isValid(s.space.sampleUniform(rng));
  return 2000 / clock.seconds() * kExecutor.concurrency();
}

}  // namespace

BatchRunner::BatchRunner(BatchSettings settings) : settings_(std::move(settings)), plan_(planBatch(settings_)) {
  settings_.validate();
}

BatchRunner::~BatchRunner() = default;
HeldRun::HeldRun() = default;
HeldRun::~HeldRun() = default;

std::string BatchRunner::jobsDir() const { return settings_.out + "/" + settingName(settings_) + "/jobs"; }
std::string BatchRunner::profilesDir() const { return settings_.out + "/" + settingName(settings_) + "/profiles"; }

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
      const std::string& name = plan_[ref.run].scenario;
      rate = isRobotScenario(name) ? checksPerSecond(loadRobotScenario(name)) : checksPerSecond(loadScenario(name));
      rated_run = ref.run;
    }
    estimate += estimatedChecks(j, settings_) / rate;
  }
  std::printf("dry run: %zu jobs, %zu to do, estimated %s with threads %d (rough: the cost model is fitted on the built-in scenarios)\n",
              total, todo, formatSeconds(estimate).c_str(), kExecutor.concurrency());
}

void BatchRunner::prepareOutput(bool remove_temporaries) const {
  fs::create_directories(jobsDir());
  fs::create_directories(settings_.out + "/roadmaps");
  if (remove_temporaries) removeTemporaries(settings_.out);
}

unsigned BatchRunner::workers() const {
  return settings_.jobs ? settings_.jobs : static_cast<unsigned>(kExecutor.concurrency());
}

BatchRunStats BatchRunner::run() {
  // Another shard may be writing to the same directory at this moment.
  prepareOutput(settings_.shard.count == 1);
  std::vector<std::vector<const Job*>> todo(plan_.size());  // per run, the costliest first
  std::size_t total = 0;
  for (const JobRef ref : shardJobs(plan_, settings_))
    if (!finished(job(ref))) todo[ref.run].push_back(&job(ref)), ++total;
  for (auto& jobs : todo)
    std::ranges::stable_sort(jobs, std::greater<>(), [&](const Job* j) { return estimatedChecks(*j, settings_); });
  const Stopwatch clock;
  const double cpu_before = cpuSeconds();
  ProgressPrinter progress;
  const std::size_t ran = runScheduled(todo, total, progress);
  progress.finish();
  return {ran, clock.seconds(), cpuSeconds() - cpu_before, kExecutor.concurrency()};
}

// Each free worker takes the costliest job waiting in a loaded run (loaded:
// its PRM* roadmap built or read, and evaluated); when none waits, it loads
// the next run, while fewer runs than workers are loaded. A run is dropped
// when its last job ends. So the longest job of a run starts first, the
// next run starts while a run's last jobs end, and a few runs' roadmaps are
// in memory at a time.
std::size_t BatchRunner::runScheduled(const std::vector<std::vector<const Job*>>& todo, std::size_t total,
                                      ProgressPrinter& progress) const {
  struct Loaded {
    std::unique_ptr<LoadedRun> run;
    std::size_t next = 0;  // into todo[r]
    int running = 0;
  };
  const unsigned count = workers();
  std::mutex mutex;
  std::condition_variable changed;
  std::map<std::size_t, Loaded> loaded;
  std::size_t next_run = 0, loading = 0, done = 0;
  std::vector<std::string> running;  // what is under way (job ids, runs' PRM* builds), for the progress line
  std::map<std::string, std::string> latest;  // concurrent work: each one's last progress, in the batch line
  std::exception_ptr failure;
  const auto report = [&] {
    std::string now;
    for (const auto& id : running) {
      now += (now.empty() ? "now " : "; ") + id;
      if (const auto it = latest.find(id); it != latest.end()) now += " (" + it->second + ")";
    }
    progress(Progress{"batch jobs", done, total, now});
  };
  // One worker prints its work's own progress lines; concurrent ones would
  // interleave, so each puts its last figures into the batch line instead
  // (which the printer shows at most every 10 s in a log).
  const auto progressOf = [&](const std::string& what) -> ProgressFn {
    if (count == 1) return innerProgress(&progress, what);
    return [&, what](const Progress& p) {
      const std::lock_guard lock(mutex);
      latest[what] = brief(p);
      report();
    };
  };
  const auto ended = [&](const std::string& what) {
    std::erase(running, what);
    latest.erase(what);
  };
  const auto work = [&] {
    std::unique_lock lock(mutex);
    while (!failure) {
      Loaded* best = nullptr;
      const Job* job = nullptr;
      for (auto& [r, l] : loaded)
        if (l.next < todo[r].size() &&
            (!job || estimatedChecks(*todo[r][l.next], settings_) > estimatedChecks(*job, settings_)))
          best = &l, job = todo[r][l.next];
      if (job) {
        ++best->next, ++best->running;
        running.push_back(job->id());
        report();
        lock.unlock();
        runJob(*best->run, *job, progressOf(job->id()));
        lock.lock();
        --best->running, ++done;
        ended(job->id());
        for (auto it = loaded.begin(); it != loaded.end();)
          it = it->second.running == 0 && it->second.next == todo[it->first].size() ? loaded.erase(it) : std::next(it);
        changed.notify_all();
        continue;
      }
      while (next_run < todo.size() && todo[next_run].empty()) ++next_run;
      if (next_run < todo.size() && loaded.size() + loading < count) {
        const std::size_t r = next_run++;
        ++loading;
        const std::string what = plan_[r].label + " run " + std::to_string(plan_[r].run) + " PRM*";
        running.push_back(what);
        lock.unlock();
        auto run = loadRun(plan_[r], progressOf(what));
        lock.lock();
        --loading;
        ended(what);
        loaded[r].run = std::move(run);
        changed.notify_all();
        continue;
      }
      if (loaded.empty() && loading == 0 && next_run >= todo.size()) return;
      changed.wait(lock);
    }
  };
  // A failing job stops the batch once the jobs under way end; the first error is rethrown.
  const auto guarded = [&] {
    try {
      work();
    } catch (...) {
      std::lock_guard lock(mutex);
      if (!failure) failure = std::current_exception();
      changed.notify_all();
    }
  };
  std::vector<std::thread> threads;
  for (unsigned w = 1; w < count; ++w) threads.emplace_back(guarded);
  guarded();
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  return done;
}

void BatchRunner::runJob(JobRef ref, HeldRun& cache) const {
  auto& context = cache.context_;
  if (!context || context->run != &plan_[ref.run]) {
    context.reset();  // one run's roadmap in memory at a time
    context = loadRun(plan_[ref.run], {});
  }
  runJob(*context, job(ref), {});
}

std::unique_ptr<LoadedRun> BatchRunner::loadRun(const BatchRun& run, const ProgressFn& progress) const {
  if (isRobotScenario(run.scenario)) return loadRunOf(run, loadRobotScenario(run.scenario), progress);
  return loadRunOf(run, loadScenario(run.scenario), progress);
}

template <class Sc>
std::unique_ptr<LoadedRun> BatchRunner::loadRunOf(const BatchRun& run, Sc scenario, const ProgressFn& progress) const {
  auto c = std::make_unique<LoadedRunOf<Sc>>(&run, std::move(scenario));
  const PrmSettings prm = prmSettingsOf(settings_, run.seed);
  const std::string roadmap_path = roadmapPath(run);
  checkOutputTarget(roadmap_path);  // before PRM* spends its time
  const std::string params =
      generatorParameters(settings_.generator, prm, c->scenario.space.dimension(), settings_.ompl_phases).dump();
  const bool built = buildOnce(
      roadmap_path,
      [&] {
        auto g = generateRoadmap(settings_.generator, c->scenario, prm, kExecutor, progress, settings_.ompl_phases);
        c->original = std::move(g.roadmap);
        c->generated = {g.seconds, g.collision_checks, g.distance_queries};
        saveRoadmap(roadmap_path, c->original, roadmapInfo(run.scenario, c->scenario, g.generator, params, run.seed));
      },
      settings_.rank_timeout);
  if (!built) {
    auto stored = loadStoredRoadmap(roadmap_path, c->scenario);
    if (stored.info.scenario_hash != c->scenario.hash || stored.info.parameters != params)
      throw InputError(roadmap_path, "attributes", "cached roadmap does not match this batch (delete it to rebuild)");
    c->original = std::move(stored.roadmap);
  }
  c->queries = drawQueries(c->scenario, settings_.queries, run.seed);
  c->samples = drawConnectivitySamples(c->scenario, settings_.connectivity, run.seed);
  if (settings_.simplify) c->refine = simplifyingRefiner(c->scenario, run.seed);
  c->pairs = drawVertexPairs(c->original.originalCount(), settings_.queries, run.seed);
  c->base = evaluateRoadmap(c->scenario, c->original, c->queries, c->samples, kExecutor, settings_.certificates, c->refine,
                            0, c->pairs);
  double mean_length = 0;
  std::size_t answered = 0;
  for (const auto& l : c->base.lengths)
    if (l) mean_length += *l, ++answered;
  c->original_record = {run.label,
                        settingName(settings_),
                        run.run,
                        run.seed,
                        nlohmann::json::parse(params),
                        c->original.vertexCount(),
                        c->original.edgeCount(),
                        answered ? mean_length / static_cast<double>(answered) : 0.0,
                        c->base.answered_share,
                        c->base.connectivity,
                        c->base.mean_query_seconds};
  return c;
}

void BatchRunner::runJob(const LoadedRun& c, const Job& job, const ProgressFn& progress) const {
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
    visit(c, [&](const auto& run) { sparsifyJob(run, job, progress, r); });
    r.comparison = compare(c.base, r.evaluation);
    for (const QueryProtocol p : {QueryProtocol::Joined, QueryProtocol::Graph, QueryProtocol::Vertices})
      r.by_protocol[p] = compare(c.base, r.evaluation, p);
    if (settings_.simplify) r.simplified = compareRefined(c.base, r.evaluation);
  }
  r.seconds = clock.seconds();
  writeFileAtomically(jobsDir() + "/" + r.id + ".json", toJson(r).dump() + "\n");
}

// The job's method on the run's roadmap, and the result's evaluation, into r.
template <class Run>
void BatchRunner::sparsifyJob(const Run& c, const Job& job, const ProgressFn& progress, JobRecord& r) const {
  const Method& m = *job.method;
  AttemptProfile profile;
  using Observer = decltype(sparsify::BasicRunContext<decltype(c.scenario)>::observe);
  const Observer observe = [&](const auto& g, const AttemptRecord& a) { profile.record(g, a); };
  const auto sparse =
      m.run(*job.settings, c.original, {c.scenario, kExecutor, progress, settings_.profiles ? observe : Observer()});
  if (!profile.byTry().empty()) {
    fs::create_directories(profilesDir());
    writeFileAtomically(profilesDir() + "/" + r.id + ".json", toJson(profile, sparse.roadmap).dump(1) + "\n");
  }
  r.method = &m;
  r.settings = job.settings;
  r.parameters = m.toJson(*job.settings);
  r.parameters.update(sparse.facts);
  r.counters = nlohmann::json{{"stats", sparse.stats.toJson()}};
  r.collision_checks = sparse.collision_checks, r.distance_queries = sparse.distance_queries;
  r.sparsify_seconds = sparse.seconds;
  r.evaluation = evaluateRoadmap(c.scenario, sparse.roadmap, c.queries, c.samples, kExecutor, settings_.certificates,
                                 c.refine, 0, c.pairs);
}

}  // namespace rsec::app
