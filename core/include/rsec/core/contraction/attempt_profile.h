#pragma once
// Where RSEC's attempts go: a tally of every committed attempt (an
// AttemptRecord, given to Rsec::run's observer), so that a re-insertion rule
// can be chosen from data. Per try number, how many attempts were made
// and how many contracted; per kind of outcome, the attempts, collision
// checks, distance queries and seconds spent; which neighbour refused a
// motion; and, for an edge contracted after failed tries, what had changed
// since its last failure.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <unordered_map>

#include "rsec/core/contraction/rsec.h"

namespace rsec {

class AttemptProfile {
 public:
  // What decided an attempt.
  // A motion refusal is the suspect's (the last blocker, checked first)
  // again, or another neighbour's.
  enum Outcome { kContracted, kDrift, kPoint, kSuspectBlocked, kOtherBlocked, kPaths, kOutcomes };
  // What had changed, for an edge contracted at a later try, since its last failure.
  enum Change {
    kAfterDrift,         // the drift bound refused: only the new random point can tell
    kAfterPoint,         // p was in collision: only the new point
    kBlockerGone,        // a motion refused, and its neighbour has been contracted away since
    kBlockerStayed,      // a motion refused, its neighbour still stands: the new point passed it
    kAfterPaths,         // the relaxed test or the guard refused
    kChanges
  };
  struct Cost {
    std::uint64_t attempts = 0, collision_checks = 0, distance_queries = 0;
    double seconds = 0;
  };
  struct TryCount {
    std::uint64_t attempts = 0, contracted = 0;
  };

  // `g`: the roadmap after the commit (of either state space).
  template <class G>
  void record(const G& g, const AttemptRecord& a) {
    record(g, g.originalCount(), a);
  }

  static const char* name(Outcome o);
  static const char* name(Change c);

  const std::map<std::uint32_t, TryCount>& byTry() const { return by_try_; }  // by tries before the attempt
  const Cost& cost(Outcome o) const { return cost_[o]; }
  std::uint64_t changed(Change c) const { return changes_[c]; }
  // Motion refusals by a vertex made by a contraction (not an original one).
  std::uint64_t blockedByNewVertex() const { return by_new_vertex_; }
  // Edges that failed at least once and were never contracted, by their last refusal.
  std::array<std::uint64_t, kOutcomes> neverContracted(const RoadmapGraph& g) const;

 private:
  void record(const RoadmapGraph& g, std::size_t original_count, const AttemptRecord& a);
  struct Failure {
    Outcome outcome;
    VertexId blocker;
  };
  std::map<std::uint32_t, TryCount> by_try_;
  std::array<Cost, kOutcomes> cost_{};
  std::array<std::uint64_t, kChanges> changes_{};
  std::uint64_t by_new_vertex_ = 0;
  std::size_t original_count_ = 0;  // ids at and above it were made by contractions
  std::unordered_map<std::uint64_t, Failure> last_failure_;  // edge key -> its last failure
};

}  // namespace rsec
