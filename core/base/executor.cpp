#include "rsec/core/base/executor.h"

#include <algorithm>

namespace rsec {

void SerialExecutor::forEach(std::size_t n, const std::function<void(std::size_t)>& body) const {
  for (std::size_t i = 0; i < n; ++i) body(i);
}

bool SerialExecutor::allOf(std::size_t n, const std::function<bool(std::size_t, const std::atomic<bool>&)>& pred,
                           std::size_t* started) const {
  const std::atomic<bool> never{false};
  for (std::size_t i = 0; i < n; ++i) {
    if (!pred(i, never)) {
      if (started) *started = i + 1;
      return false;
    }
  }
  if (started) *started = n;
  return true;
}

std::optional<std::size_t> SerialExecutor::firstFailure(
    std::size_t n, const std::function<bool(std::size_t, const std::atomic<bool>&)>& pred, std::size_t* started) const {
  std::size_t ran = 0;
  const bool all = allOf(n, pred, &ran);
  if (started) *started = ran;
  return all ? std::nullopt : std::optional(ran - 1);
}

void forEachReporting(const Executor& ex, std::size_t n, const std::string& stage, const ProgressFn& progress,
                      const std::function<void(std::size_t)>& body) {
  constexpr std::size_t kChunk = 2048;  // pieces between reports
  if (!progress) return ex.forEach(n, body);
  for (std::size_t begin = 0; begin < n; begin += kChunk) {
    const std::size_t count = std::min(kChunk, n - begin);
    ex.forEach(count, [&](std::size_t i) { body(begin + i); });
    progress(Progress{stage, begin + count, n, {}});
  }
}

}  // namespace rsec
