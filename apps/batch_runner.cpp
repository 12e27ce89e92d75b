#include "batch_runner.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "batch_rows.h"
#include "console.h"
#include "json_records.h"
#include "roadmap_files.h"
#include "rsec/core/evaluation.h"
#include "rsec/core/prm_star.h"
#include "rsec/core/rsec.h"
#include "rsec/core/spanner.h"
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
ProgressFn innerProgress(const BatchSettings& b, ProgressPrinter& printer, const std::string& what) {
  if (b.jobs != 1) return {};
  return [&printer, what](const Progress& p) { printer(Progress{what + " " + p.stage, p.done, p.total, p.detail}); };
}

}  // namespace

BatchRunner::BatchRunner(BatchSettings settings) : settings_(std::move(settings)), plan_(planBatch(settings_)) {
  settings_.validate();
}

std::string BatchRunner::jobsDir() const { return settings_.out + "/" + settingName(settings_) + "/jobs"; }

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
  for (const BatchRun& run : plan_) {
    const PrmSettings prm = prmSettingsOf(settings_, run.seed);
    // Rough model from this machine's single-thread checks/s: ~40 checks per
    // motion, candidate edges ~0.8·N·k. An RSEC job costs (2 + k/40) PRM*
    // builds: measured on cubicles as 2.7-3.6 at k = 28 and 4.7 at k = 110.
    const Scenario s = loadScenario(run.scenario);
    Rng rng(1);
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < 2000; ++i) s.world->isValid(s.space.sampleUniform(rng));
    const double rate = 2000 / since(t0) * kExecutor.concurrency();
    const double generate = 0.8 * prm.vertices * prm.effectiveK() * 40 / rate;
    const double evaluate = (2.0 * settings_.queries + settings_.connectivity) * prm.effectiveK() * 40 / rate;
    for (const Job& job : run.jobs) {
      ++total;
      const bool done = finished(job);
      std::printf("%-6s %s\n", done ? "done" : "todo", job.id().c_str());
      if (done) continue;
      ++todo;
      estimate += job.kind == JobKind::Original ? generate + evaluate
                  : job.kind == JobKind::Rsec   ? (2 + prm.effectiveK() / 40.0) * generate + evaluate
                                                : evaluate;
    }
  }
  std::printf("dry run: %zu jobs, %zu to do, estimated %s with threads %d (rough: RSEC time grows with the drift)\n",
              total, todo, formatSeconds(estimate).c_str(), kExecutor.concurrency());
}

std::size_t BatchRunner::run() {
  fs::create_directories(jobsDir());
  fs::create_directories(settings_.out + "/roadmaps");
  removeTemporaries(settings_.out);
  std::size_t total = 0, done = 0;
  for (const BatchRun& r : plan_)
    for (const Job& j : r.jobs) total += !finished(j);
  ProgressPrinter progress;
  for (const BatchRun& r : plan_) runOne(r, done, total, progress);
  progress.finish();
  return done;
}

void BatchRunner::runOne(const BatchRun& run, std::size_t& done, std::size_t total, ProgressPrinter& progress) {
  std::vector<const Job*> todo;
  for (const Job& j : run.jobs)
    if (!finished(j)) todo.push_back(&j);
  if (todo.empty()) return;

  const Scenario scenario = loadScenario(run.scenario);
  const PrmSettings prm = prmSettingsOf(settings_, run.seed);
  const std::string roadmap_path = settings_.out + "/roadmaps/" + run.label + "-" + settingName(settings_) + "-run" +
                                   std::to_string(run.run) + ".h5";
  checkOutputTarget(roadmap_path);  // before PRM* spends its time
  const std::string params = toJson(prm).dump();
  Roadmap original;
  double generate_seconds = 0;
  std::uint64_t generate_checks = 0, generate_distances = 0;
  if (fs::exists(roadmap_path)) {
    StoredRoadmap stored = loadRoadmap(roadmap_path);
    if (stored.info.scenario_hash != scenario.hash || stored.info.parameters != params)
      throw InputError(roadmap_path, "attributes", "cached roadmap does not match this batch (delete it to rebuild)");
    original = std::move(stored.roadmap);
  } else {
    PrmStar builder(scenario, prm, kExecutor);
    original = builder.build(innerProgress(settings_, progress, run.label + " run " + std::to_string(run.run) + " PRM*"));
    generate_seconds = builder.stats().seconds;
    generate_checks = builder.stats().collision_checks;
    generate_distances = builder.stats().distance_queries;
    saveRoadmap(roadmap_path, original, roadmapInfo(run.scenario, scenario, "prm_star", params, run.seed));
  }
  const auto queries = drawQueries(scenario, settings_.queries, run.seed);
  const auto samples = drawConnectivitySamples(scenario, settings_.connectivity, run.seed);
  const RoadmapEvaluation base = evaluateRoadmap(scenario, original, queries, samples, kExecutor, settings_.certificates);
  double mean_length = 0;
  std::size_t answered = 0;
  for (const auto& l : base.lengths)
    if (l) mean_length += *l, ++answered;
  const nlohmann::json original_row = {{"scenario", run.label},
                      {"setting", settingName(settings_)},
                      {"run", run.run},
                      {"seed", run.seed},
                      {"prm", toJson(prm)},
                      {"vertices", original.vertexCount()},
                      {"edges", original.edgeCount()},
                      {"mean_length", answered ? mean_length / answered : 0.0},
                      {"answered_share", base.answered_share},
                      {"connectivity", base.connectivity},
                      {"mean_query_seconds", base.mean_query_seconds}};

  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i; (i = next++) < todo.size();) {
      const Job& job = *todo[i];
      {
        std::lock_guard lock(mutex);
        progress(Progress{"batch jobs", done, total, "now " + job.id()});
      }
      const auto t0 = std::chrono::steady_clock::now();
      nlohmann::json row{{"id", job.id()}, {"original", original_row}};
      if (job.kind == JobKind::Original) {
        row["kind"] = "original";
        row["generate_seconds"] = generate_seconds;
        row["generate_collision_checks"] = generate_checks;
        row["generate_distance_queries"] = generate_distances;
        nlohmann::json lengths = nlohmann::json::array();
        for (const auto& l : base.lengths) lengths.push_back(l ? nlohmann::json(*l) : nlohmann::json(nullptr));
        row["lengths"] = lengths;
      } else {
        Roadmap sparse;
        if (job.kind == JobKind::Rsec) {
          RsecSettings st;
          st.drift = job.drift;
          st.heuristic = parseEdgeOrder(job.heuristic);
          st.seed = job.seed;
          st.certificates = settings_.certificates;
          Rsec rsec(scenario, st, kExecutor);
          sparse = rsec.run(original, innerProgress(settings_, progress, job.id()));
          row["kind"] = "rsec";
          row["parameters"] = toJson(st);
          row["collision_checks"] = rsec.stats().collision_checks;
          row["distance_queries"] = rsec.stats().distance_queries;
          row["attempts"] = rsec.stats().attempts;
          row["contractions"] = rsec.stats().contractions;
        } else {
          sparse = baswanaSenSpanner(original, job.k, job.seed);
          row["kind"] = "spanner";
          row["parameters"] = spannerParameters("spanner", {job.k, SpannerSettings{}.stretch, job.seed});
          row["collision_checks"] = 0;
          row["distance_queries"] = 0;
        }
        row["sparsify_seconds"] = since(t0);
        const RoadmapEvaluation e = evaluateRoadmap(scenario, sparse, queries, samples, kExecutor, settings_.certificates);
        row["evaluation"] = toJson(e);
        row["comparison"] = toJson(compare(base, e));
      }
      row["seconds"] = since(t0);
      writeFileAtomically(jobsDir() + "/" + job.id() + ".json", row.dump() + "\n");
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
