#pragma once
// The seam between the algorithms (core/) and how their independent pieces
// run. core/ holds the serial executor; parallel/ holds the TBB one. An
// algorithm written against Executor gives the same result with either,
// because every piece writes only its own output slot.
#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "rsec/core/base/progress.h"

namespace rsec {

class Executor {
 public:
  virtual ~Executor() = default;
  // Calls body(i) once for every i in [0, n), in any order.
  virtual void forEach(std::size_t n, const std::function<void(std::size_t)>& body) const = 0;
  // True when pred(i) holds for every i in [0, n). Stops at the first false;
  // pieces already running see `cancelled` set and may return false early.
  // Returns how many pieces were started through `started` (for statistics).
  virtual bool allOf(std::size_t n, const std::function<bool(std::size_t, const std::atomic<bool>& cancelled)>& pred,
                     std::size_t* started = nullptr) const = 0;
  // The lowest i in [0, n) for which pred(i) is false, or nothing: the
  // serial answer at any thread count. A failure at i cancels only the
  // pieces after i; those before it run to their end.
  virtual std::optional<std::size_t> firstFailure(
      std::size_t n, const std::function<bool(std::size_t, const std::atomic<bool>& cancelled)>& pred,
      std::size_t* started = nullptr) const = 0;
  virtual int concurrency() const = 0;
};

class SerialExecutor final : public Executor {
 public:
  void forEach(std::size_t n, const std::function<void(std::size_t)>& body) const override;
  bool allOf(std::size_t n, const std::function<bool(std::size_t, const std::atomic<bool>&)>& pred,
             std::size_t* started = nullptr) const override;
  std::optional<std::size_t> firstFailure(std::size_t n,
                                          const std::function<bool(std::size_t, const std::atomic<bool>&)>& pred,
                                          std::size_t* started = nullptr) const override;
  int concurrency() const override { return 1; }
};

// ex.forEach over [0, n) in chunks, `progress` told of `stage` after each
// from the calling thread (nothing to tell: one forEach).
void forEachReporting(const Executor& ex, std::size_t n, const std::string& stage, const ProgressFn& progress,
                      const std::function<void(std::size_t)>& body);

}  // namespace rsec
