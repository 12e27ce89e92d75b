#pragma once
// Running code on a given number of TBB threads (the parallel tests).
#include <tbb/task_arena.h>

#include <utility>

namespace rsec::test {

template <typename F>
auto withThreads(int threads, F&& f) {
  tbb::task_arena arena(threads);
  return arena.execute(std::forward<F>(f));
}

}  // namespace rsec::test
