#include "rsec/core/motion/detail/stretch_cutoff_tuner.h"

#include <algorithm>

namespace rsec::detail {

std::size_t StretchCutoffTuner::bestLocked() const {
  if (*std::min_element(motions_.begin(), motions_.end()) < kWarmup) return kCutoffs.size();
  return static_cast<std::size_t>(std::min_element(mean_seconds_.begin(), mean_seconds_.end()) - mean_seconds_.begin());
}

std::size_t StretchCutoffTuner::best() const {
  const std::lock_guard lock(mutex_);
  return bestLocked();
}

std::size_t StretchCutoffTuner::choose() const {
  const std::lock_guard lock(mutex_);
  const std::uint64_t n = chosen_++;
  const std::size_t fastest = bestLocked();
  if (fastest == kCutoffs.size()) return n % kCutoffs.size();  // warming up: each in turn
  if (n % kExploreEvery == 0) return (n / kExploreEvery) % kCutoffs.size();
  return fastest;
}

void StretchCutoffTuner::record(std::size_t choice, double seconds) const {
  const std::lock_guard lock(mutex_);
  const std::uint64_t n = std::min(++motions_[choice], kWindow);
  mean_seconds_[choice] += (seconds - mean_seconds_[choice]) / static_cast<double>(n);
}

}  // namespace rsec::detail
