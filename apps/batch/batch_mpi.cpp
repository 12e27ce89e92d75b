#include "batch/batch_mpi.h"

#include <cstdlib>

#include "rsec/core/base/settings_error.h"

#ifdef RSEC_HAVE_MPI
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <future>
#include <mutex>
#include <thread>

#include "batch/batch_dispatch.h"
#endif

namespace rsec::app {

bool launchedByMpi() {
  // Open MPI's mpirun, then PMIx and PMI launchers (srun, MPICH's hydra).
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

#ifndef RSEC_HAVE_MPI

int runBatchMpi(BatchRunner&, const std::function<int(std::size_t)>&) {
  throw SettingsError("rsec was built without MPI (configure with -DRSEC_MPI=ON and libopenmpi-dev); "
                      "run it without mpirun, or split the batch with --shard I/N");
}

#else

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

enum Tag : int { kRequest = 1, kHeartbeat = 2, kAssign = 3 };
enum Report : int { kNothing = 0, kOk = 1, kFailed = 2 };  // a request's news of the previous job
constexpr int kStop = -1, kWait = -2;                       // an assignment that is not a job

class MpiSession {
 public:
  MpiSession() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    if (provided < MPI_THREAD_FUNNELED) {
      MPI_Finalize();
      throw std::runtime_error("MPI: this MPI library cannot run TBB threads beside MPI (no MPI_THREAD_FUNNELED)");
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiSession() { MPI_Finalize(); }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  // Ends every rank with `code`. MPI_Finalize waits for every rank, also a
  // dead one, so after a death only MPI_Abort lets the launcher return.
  [[noreturn]] void abort(int code) const {
    std::fflush(stdout);
    std::fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, code);
    std::exit(code);  // not reached: MPI_Abort does not return
  }
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
};

void send(int value, int to, Tag tag) { MPI_Send(&value, 1, MPI_INT, to, tag, MPI_COMM_WORLD); }

// Runs one job on a thread of its own, calling `alive` every second meanwhile
// (only the calling thread talks MPI). A failing job is reported, not thrown:
// the batch stops handing out work and exits 1.
bool runWatched(const BatchRunner& runner, JobRef ref, HeldRun& context, int rank,
                const std::function<void()>& alive) {
  auto job = std::async(std::launch::async, [&] { runner.runJob(ref, context); });
  while (job.wait_for(1s) != std::future_status::ready) alive();
  try {
    job.get();
    return true;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rsec: rank %d: job %s failed: %s\n", rank, runner.job(ref).id().c_str(), e.what());
    return false;
  }
}

void work(const BatchRunner& runner, const std::vector<JobRef>& jobs, int rank) {
  HeldRun context;
  int news = kNothing;
  for (;;) {
    send(news, 0, kRequest);
    int assigned = kStop;
    MPI_Recv(&assigned, 1, MPI_INT, 0, kAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (assigned == kStop) return;
    news = kNothing;
    if (assigned == kWait) {
      std::this_thread::sleep_for(500ms);
      continue;
    }
    news = runWatched(runner, jobs.at(static_cast<std::size_t>(assigned)), context, rank,
                      [] { send(0, 0, kHeartbeat); })
               ? kOk
               : kFailed;
  }
}

int indexOf(const std::vector<JobRef>& jobs, JobRef ref) {
  return static_cast<int>(std::find(jobs.begin(), jobs.end(), ref) - jobs.begin());
}

std::string rankDetail(const BatchRunner& runner, const JobDispatcher& d, int ranks) {
  std::string text;
  for (int r = 0; r < ranks; ++r) {
    if (r == 4) return text + "; ...";
    const auto job = d.current(static_cast<unsigned>(r));
    text += (r ? "; " : "") + std::to_string(r) + ": " +
            (job ? runner.job(*job).id() : d.alive(static_cast<unsigned>(r)) ? "idle" : "dead");
  }
  return text;
}

// Rank 0: answers the others' requests while its own thread runs jobs too.
JobDispatcher coordinate(const BatchRunner& runner, const std::vector<JobRef>& jobs, int ranks) {
  std::vector<DispatchJob> todo;
  for (const JobRef ref : jobs)
    if (!runner.finished(runner.job(ref)))
      todo.push_back({ref, estimatedChecks(runner.job(ref), runner.settings()),
                      runner.job(ref).original()});
  std::vector<bool> on_disk;
  for (const BatchRun& run : runner.plan()) on_disk.push_back(std::filesystem::exists(runner.roadmapPath(run)));
  JobDispatcher d(std::move(todo), std::move(on_disk), static_cast<unsigned>(ranks));
  std::mutex mutex;
  std::thread own([&] {
    HeldRun context;
    for (;;) {
      JobDispatcher::Answer a;
      {
        std::lock_guard lock(mutex);
        a = d.next(0);
      }
      if (a.kind == JobDispatcher::Answer::Stop) return;
      if (a.kind == JobDispatcher::Answer::Wait) {
        std::this_thread::sleep_for(500ms);
        continue;
      }
      const bool ok = runWatched(runner, a.job, context, 0, [] {});
      std::lock_guard lock(mutex);
      d.finished(0, ok);
    }
  });
  std::vector<Clock::time_point> seen(static_cast<std::size_t>(ranks), Clock::now());
  ProgressPrinter progress;
  for (;;) {
    std::unique_lock lock(mutex);
    if (d.everyRankStopped()) break;
    progress(Progress{"batch jobs", d.done(), d.total(), rankDetail(runner, d, ranks)});
    for (int r = 1; r < ranks; ++r) {
      const auto silent = std::chrono::duration<double>(Clock::now() - seen[r]).count();
      if (d.stopped(r) || silent <= runner.settings().rank_timeout) continue;
      const auto job = d.current(r);
      std::fprintf(stderr, "\nrsec: rank %d silent for %.0f s, counted as dead%s%s\n", r, silent,
                   job ? "; lost its job " : "", job ? runner.job(*job).id().c_str() : "");
      d.lost(r);
    }
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (!flag) {
      lock.unlock();
      std::this_thread::sleep_for(20ms);
      continue;
    }
    int value = 0;
    const int from = status.MPI_SOURCE;
    MPI_Recv(&value, 1, MPI_INT, from, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    seen[from] = Clock::now();
    if (status.MPI_TAG != kRequest) continue;
    if (!d.alive(from)) {  // counted as dead, yet it speaks: stop it, its work is already written off
      send(kStop, from, kAssign);
      continue;
    }
    if (value != kNothing) d.finished(from, value == kOk);
    const JobDispatcher::Answer a = d.next(from);
    send(a.kind == JobDispatcher::Answer::Run ? indexOf(jobs, a.job)
         : a.kind == JobDispatcher::Answer::Wait ? kWait
                                                 : kStop,
         from, kAssign);
  }
  own.join();
  progress.finish();
  return d;
}

}  // namespace

int runBatchMpi(BatchRunner& runner, const std::function<int(std::size_t)>& report) {
  if (runner.settings().jobs > 1)
    throw SettingsError("--jobs: under MPI each rank runs one job at a time; start more ranks instead");
  if (runner.settings().shard.count != 1) throw SettingsError("--shard: not under MPI (rank 0 hands out the jobs)");
  const MpiSession mpi;
  const std::vector<JobRef> jobs = allJobs(runner.plan());
  if (mpi.rank() != 0) {
    work(runner, jobs, mpi.rank());
    return 0;
  }
  // Before any rank has a job, so no temporary removed here is still being written.
  runner.prepareOutput(true);
  const JobDispatcher d = coordinate(runner, jobs, mpi.size());
  int code = report(d.done());
  if (const auto f = d.failure()) {
    std::fprintf(stderr, "rsec: error: job %s failed (see its rank's message above)\n", runner.job(*f).id().c_str());
    code = 1;
  }
  if (d.deadRanks()) {
    std::fprintf(stderr,
                 "rsec: %zu rank(s) died, %zu job(s) lost with them; rerun the batch to finish them. Ending the MPI "
                 "job with MPI_Abort (MPI_Finalize would wait for the dead)\n",
                 d.deadRanks(), d.lostJobs().size());
    mpi.abort(d.lostJobs().empty() ? code : 1);
  }
  return code;
}

#endif

}  // namespace rsec::app
