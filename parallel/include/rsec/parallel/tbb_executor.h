#pragma once
// The TBB implementation of core's Executor seam: pieces run as tasks of the
// current arena; allOf and firstFailure run them speculatively, workers
// taking pieces in order from a shared cursor; in allOf the first failure
// stops the rest, in firstFailure only the pieces after it.
#include "rsec/core/base/executor.h"

namespace rsec {

class TbbExecutor final : public Executor {
 public:
  void forEach(std::size_t n, const std::function<void(std::size_t)>& body) const override;
  bool allOf(std::size_t n, const std::function<bool(std::size_t, const std::atomic<bool>&)>& pred,
             std::size_t* started = nullptr) const override;
  std::optional<std::size_t> firstFailure(std::size_t n,
                                          const std::function<bool(std::size_t, const std::atomic<bool>&)>& pred,
                                          std::size_t* started = nullptr) const override;
  int concurrency() const override;
};

}  // namespace rsec
