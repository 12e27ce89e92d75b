#include "rsec/parallel/tbb_executor.h"

#include <algorithm>
#include <limits>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace rsec {

void TbbExecutor::forEach(std::size_t n, const std::function<void(std::size_t)>& body) const {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) body(i);
  });
}

// Workers take pieces from a shared cursor, in index order: callers order the
// pieces most-likely-to-fail first, so every worker starts on those (a
// recursive split would start the second worker half-way down the list).
bool TbbExecutor::allOf(std::size_t n, const std::function<bool(std::size_t, const std::atomic<bool>&)>& pred,
                        std::size_t* started) const {
  std::atomic<bool> failed{false};
  std::atomic<std::size_t> cursor{0};
  const std::size_t workers = std::min<std::size_t>(n, static_cast<std::size_t>(concurrency()));
  const auto work = [&] {
    while (!failed.load(std::memory_order_relaxed)) {
      const std::size_t i = cursor.fetch_add(1, std::memory_order_relaxed);
      if (i >= n) return;
      if (!pred(i, failed)) failed.store(true, std::memory_order_relaxed);
    }
  };
  if (workers > 1) {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, workers, 1),
        [&](const tbb::blocked_range<std::size_t>& r) {
          for (std::size_t w = r.begin(); w != r.end(); ++w) work();
        },
        tbb::simple_partitioner());
  } else {
    work();
  }
  if (started) *started = std::min(cursor.load(), n);
  return !failed.load();
}

namespace {

// Runs work(w) once per worker w < workers, each as one TBB task.
template <typename Work>
void onWorkers(std::size_t workers, Work&& work) {
  if (workers <= 1) return work(0);
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, workers, 1),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t w = r.begin(); w != r.end(); ++w) work(w);
      },
      tbb::simple_partitioner());
}

}  // namespace

// Each worker has its own cancellation flag: a failure at i cancels the
// workers busy after i, and the pieces before it run on, so the lowest
// failing index is the serial one. (A worker publishes its piece before it
// reads `lowest`, a failing one lowers `lowest` before it reads the pieces,
// all sequentially consistent: so either the failing worker sees a later
// piece and cancels it, or that piece's worker sees the failure and skips.)
std::optional<std::size_t> TbbExecutor::firstFailure(
    std::size_t n, const std::function<bool(std::size_t, const std::atomic<bool>&)>& pred, std::size_t* started) const {
  struct Worker {
    std::atomic<std::size_t> current{0};
    std::atomic<bool> cancelled{false};
  };
  std::atomic<std::size_t> cursor{0}, lowest{n};
  const std::size_t count = std::min<std::size_t>(n, static_cast<std::size_t>(concurrency()));
  std::vector<Worker> workers(std::max<std::size_t>(count, 1));
  onWorkers(count, [&](std::size_t w) {
    Worker& me = workers[w];
    for (;;) {
      me.cancelled.store(false);
      const std::size_t i = cursor.fetch_add(1);
      me.current.store(i);
      if (i >= n || i > lowest.load()) return;
      if (pred(i, me.cancelled) || me.cancelled.load()) continue;
      std::size_t seen = lowest.load();
      while (i < seen && !lowest.compare_exchange_weak(seen, i)) {
      }
      for (Worker& other : workers)
        if (other.current.load() > i) other.cancelled.store(true);
      return;
    }
  });
  if (started) *started = std::min(cursor.load(), n);
  const std::size_t found = lowest.load();
  return found < n ? std::optional(found) : std::nullopt;
}

// The arena does not know about a global_control limit (rsec --threads), so
// the smaller of the two is what really runs.
int TbbExecutor::concurrency() const {
  const auto limit = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  return static_cast<int>(std::min<std::size_t>(limit, static_cast<std::size_t>(tbb::this_task_arena::max_concurrency())));
}

}  // namespace rsec
