#pragma once
// The hybrid the paper proposes for dense roadmaps (Section V): the
// Baswana–Sen spanner with a small k to lower the degree, then RSEC on what
// it left. The spanner keeps every vertex and its ancestors, so RSEC's drift
// bound holds against the original roadmap.
#include "rsec/core/rsec.h"

namespace rsec {

struct HybridSettings : RsecSettings {
  unsigned spanner_k = 2;  // the spanner stage's k (stretch 2k - 1); its seed is RSEC's
  void validate() const;   // RSEC's settings, and spanner_k >= 1
};

class Hybrid {
 public:
  Hybrid(const Scenario& scenario, HybridSettings settings, const Executor& executor);
  Hybrid(const Scenario&, HybridSettings, const Executor&&) = delete;  // the executor must outlive it
  Roadmap run(const Roadmap& g, const ProgressFn& progress = {}, const AttemptObserver& observe = {});
  const RsecStats& stats() const { return stats_; }             // the RSEC stage's
  std::size_t spannerEdges() const { return spanner_edges_; }  // what the spanner stage left

 private:
  const Scenario& scenario_;
  HybridSettings settings_;
  const Executor& executor_;
  RsecStats stats_;
  std::size_t spanner_edges_ = 0;
};

}  // namespace rsec
