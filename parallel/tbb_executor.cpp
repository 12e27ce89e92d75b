#include "tbb_executor.h"

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

namespace rsec {

void TbbExecutor::forEach(std::size_t n, const std::function<void(std::size_t)>& body) const {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) body(i);
  });
}

bool TbbExecutor::allOf(std::size_t n, const std::function<bool(std::size_t, const std::atomic<bool>&)>& pred,
                        std::size_t* started) const {
  if (n == 0) {
    if (started) *started = 0;
    return true;
  }
  std::atomic<bool> failed{false};
  std::atomic<std::size_t> begun{0};
  tbb::task_group_context context;
  // Grain 1: each piece (a motion check) is long enough to be a task of its own.
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, n, 1),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
          if (failed.load(std::memory_order_relaxed)) return;
          begun.fetch_add(1, std::memory_order_relaxed);
          if (!pred(i, failed)) {
            failed.store(true, std::memory_order_relaxed);
            context.cancel_group_execution();
            return;
          }
        }
      },
      tbb::simple_partitioner(), context);
  if (started) *started = begun.load();
  return !failed.load();
}

// The arena does not know about a global_control limit (rsec --threads), so
// the smaller of the two is what really runs.
int TbbExecutor::concurrency() const {
  const auto limit = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  return static_cast<int>(std::min<std::size_t>(limit, static_cast<std::size_t>(tbb::this_task_arena::max_concurrency())));
}

}  // namespace rsec
