#pragma once
// Which uncertified stretches of a motion get a clearance query, learnt from
// the time motions take. A query at a stretch's middle replaces the checks
// its certificate covers; whether that pays depends on the meshes and on
// where the motions run, not on the two calls' average costs: the checks a
// certificate skips are the cheap ones far from obstacles, the queries that
// cover little the dear ones near them. (On OMPL.app's alpha, certificates
// cost 20 % more time than none while halving the checks; on its cubicles
// they save 25 %.) So each motion takes one of a few stretch cutoffs, the
// last of which never queries, its wall time is recorded against that
// cutoff, and once each cutoff is measured the fastest serves, with one
// motion in kExploreEvery still trying the others as the motions change.
// Only the cost of an answer changes, never the answer. Thread-safe.
#include <array>
#include <climits>
#include <cstdint>
#include <mutex>

namespace rsec::detail {

class StretchCutoffTuner {
 public:
  static constexpr std::array<int, 8> kCutoffs{4, 8, 16, 32, 64, 128, 256, INT_MAX};

  // The index into kCutoffs the next motion uses.
  std::size_t choose() const;
  void record(std::size_t choice, double seconds) const;
  // The fastest cutoff measured so far (kCutoffs.size() before any is).
  std::size_t best() const;

 private:
  static constexpr std::uint64_t kWarmup = 32;        // motions per cutoff before the fastest is trusted
  static constexpr std::uint64_t kExploreEvery = 32;  // then one motion in this many tries another
  static constexpr std::uint64_t kWindow = 4096;      // a cutoff's mean follows its last few thousand motions
  std::size_t bestLocked() const;

  mutable std::mutex mutex_;
  mutable std::array<double, kCutoffs.size()> mean_seconds_{};
  mutable std::array<std::uint64_t, kCutoffs.size()> motions_{};
  mutable std::uint64_t chosen_ = 0;
};

}  // namespace rsec::detail
