#include "rsec/core/contraction/attempt_profile.h"

#include "rsec/core/contraction/detail/edge_queue.h"

namespace rsec {

namespace {

AttemptProfile::Outcome outcomeOf(const AttemptRecord& a) {
  if (a.contracted) return AttemptProfile::kContracted;
  switch (a.result) {
    case CheckResult::DriftViolated: return AttemptProfile::kDrift;
    case CheckResult::PointInvalid: return AttemptProfile::kPoint;
    case CheckResult::MotionBlocked:
      return a.blocker == a.suspect ? AttemptProfile::kSuspectBlocked : AttemptProfile::kOtherBlocked;
    case CheckResult::Contractible: break;
  }
  return AttemptProfile::kPaths;
}

}  // namespace

void AttemptProfile::record(const RoadmapGraph& g, std::size_t original_count, const AttemptRecord& a) {
  if (original_count_ == 0) original_count_ = original_count;
  const Outcome outcome = outcomeOf(a);
  auto& t = by_try_[a.tries];
  ++t.attempts;
  t.contracted += outcome == kContracted;
  Cost& c = cost_[outcome];
  ++c.attempts, c.collision_checks += a.collision_checks, c.distance_queries += a.distance_queries;
  c.seconds += a.seconds;
  const std::uint64_t key = edgeKey(a.u, a.v);
  if (outcome != kContracted) {
    const VertexId blocker = a.blocker.value_or(0);
    by_new_vertex_ += a.blocker && blocker >= original_count_;
    last_failure_[key] = {outcome, blocker};
    return;
  }
  const auto it = last_failure_.find(key);
  if (it == last_failure_.end()) return;
  const Failure f = it->second;
  last_failure_.erase(it);
  switch (f.outcome) {
    case kDrift: ++changes_[kAfterDrift]; break;
    case kPoint: ++changes_[kAfterPoint]; break;
    case kSuspectBlocked:
    case kOtherBlocked: ++changes_[g.alive(f.blocker) ? kBlockerStayed : kBlockerGone]; break;
    default: ++changes_[kAfterPaths];
  }
}

std::array<std::uint64_t, AttemptProfile::kOutcomes> AttemptProfile::neverContracted(const RoadmapGraph& g) const {
  std::array<std::uint64_t, kOutcomes> out{};
  for (const auto& [key, f] : last_failure_) {
    const auto u = static_cast<VertexId>(key >> 32), v = static_cast<VertexId>(key & 0xffffffffu);
    out[f.outcome] += g.alive(u) && g.alive(v);  // edges whose end went have no say
  }
  return out;
}

const char* AttemptProfile::name(Outcome o) {
  static constexpr const char* kNames[] = {"contracted", "drift", "point_in_collision", "blocked_by_the_suspect",
                                           "blocked_by_another", "paths"};
  return kNames[o];
}

const char* AttemptProfile::name(Change c) {
  static constexpr const char* kNames[] = {"after_drift", "after_point_in_collision", "blocker_gone", "blocker_stayed",
                                           "after_paths"};
  return kNames[c];
}

}  // namespace rsec
