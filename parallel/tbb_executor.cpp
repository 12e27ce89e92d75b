#include "rsec/parallel/tbb_executor.h"

#include <algorithm>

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

// The arena does not know about a global_control limit (rsec --threads), so
// the smaller of the two is what really runs.
int TbbExecutor::concurrency() const {
  const auto limit = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  return static_cast<int>(std::min<std::size_t>(limit, static_cast<std::size_t>(tbb::this_task_arena::max_concurrency())));
}

}  // namespace rsec
