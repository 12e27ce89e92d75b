#include "rsec/core/contraction/detail/contractibility.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace rsec {

namespace {
// Larger ancestor sets are scanned in blocks by the executor; smaller ones
// inline (a task dispatch would cost more than the scan).
constexpr std::size_t kDriftBlock = 4096;
// SE3Space::rotationDistance reads angles below ~4.5e-5 as 0, so computed
// distances may break the triangle inequality by about 1e-4 (a joint space's
// only by rounding: the same margin serves).
constexpr double kPretestMargin = 4e-4;
// The screen's passes over the motions, each the next states of their
// bisection orders: the middle first, then the two quarters (results/README.md).
constexpr std::array<std::array<int, 2>, 2> kScreenPasses{{{0, 1}, {1, 3}}};
}  // namespace

CheckStats& CheckStats::operator+=(const CheckStats& o) {
  motion_checks += o.motion_checks, motions_skipped += o.motions_skipped, drift_failures += o.drift_failures;
  drift_scans += o.drift_scans, point_failures += o.point_failures, motion_failures += o.motion_failures;
  point_clearances += o.point_clearances, screen_refutations += o.screen_refutations;
  return *this;
}

template <class Sc>
BasicContractibilityChecker<Sc>::BasicContractibilityChecker(const BasicLocalPlanner<Sc>& planner,
                                                             const Executor& executor, double drift_bound,
                                                             std::size_t relax)
    : planner_(planner),
      executor_(executor),
      drift_bound_(drift_bound),
      margin_(kPretestMargin + 1e-9 * drift_bound),
      relax_(relax) {}

template <class Sc>
double BasicContractibilityChecker<Sc>::ancestorRadius(const Roadmap& g, std::span<const VertexId> ancestors, const State& s) {
  double r = 0;
  for (VertexId a : ancestors) r = std::max(r, g.distance(g.originalState(a), s));
  return r;
}

template <class Sc>
bool BasicContractibilityChecker<Sc>::scanHolds(const Roadmap& g, std::span<const VertexId> ancestors, const State& p) const {
  const auto within = [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      if (g.distance(g.originalState(ancestors[i]), p) > drift_bound_) return false;
    return true;
  };
  if (ancestors.size() <= kDriftBlock) return within(0, ancestors.size());
  const std::size_t blocks = (ancestors.size() + kDriftBlock - 1) / kDriftBlock;
  return executor_.allOf(blocks, [&](std::size_t b, const std::atomic<bool>&) {
    return within(b * kDriftBlock, std::min(ancestors.size(), (b + 1) * kDriftBlock));
  });
}

// With r the ancestor radius of x and dp = |p x|, the triangle inequality puts
// every ancestor's distance to p within [|dp - r|, dp + r] (the farthest one
// at least |dp - r| away), so most answers need no scan.
template <class Sc>
bool BasicContractibilityChecker<Sc>::driftHolds(const Roadmap& g, VertexId x, double radius, const State& p,
                                        CheckStats& stats) const {
  const double dp = g.distance(g.state(x), p);
  if (dp + radius <= drift_bound_ - margin_) return true;
  if (std::fabs(dp - radius) > drift_bound_ + margin_) return false;
  ++stats.drift_scans;
  return scanHolds(g, g.ancestors(x), p);
}

template <class Sc>
bool BasicContractibilityChecker<Sc>::driftUnreachable(const Roadmap& g, const VertexFacts& facts, VertexId u, VertexId v,
                                              double t_lo, double t_hi) const {
  const double w = g.distance(g.state(u), g.state(v));
  if (!(w > kPretestMargin)) return false;
  // |p u| is t·w up to interpolation rounding and rotationDistance's clamp.
  const double reach = drift_bound_ + margin_ + kPretestMargin + 1e-9 * w;
  const double ru = facts.ancestor_radius[u], rv = facts.ancestor_radius[v];
  const double lo = std::max({t_lo, (ru - reach) / w, 1.0 - (rv + reach) / w});
  const double hi = std::min({t_hi, (ru + reach) / w, 1.0 - (rv - reach) / w});
  return lo > hi;
}

// By the triangle inequality, |a p| + |p b| >= |a b| > 2·bound puts one of
// them beyond it; the margin covers rotationDistance's clamp and rounding.
// Every ancestor pair is within r(u) + |uv| + r(v), so most edges need no
// scan; otherwise the pair is sought from each end's ancestor farthest from
// the other end, and the other end's farthest from that one.
template <class Sc>
bool BasicContractibilityChecker<Sc>::ancestorsApart(const Roadmap& g, const VertexFacts& facts, VertexId u, VertexId v) const {
  const double apart = 2 * (drift_bound_ + margin_);
  if (facts.ancestor_radius[u] + g.distance(g.state(u), g.state(v)) + facts.ancestor_radius[v] <= apart)
    return false;
  const auto farthest = [&](VertexId x, const State& from) {
    const State* best = &g.state(x);
    double most = -1;
    for (VertexId a : g.ancestors(x))
      if (const double d = g.distance(g.originalState(a), from); d > most) most = d, best = &g.originalState(a);
    return *best;
  };
  for (const auto& [x, y] : {std::pair{u, v}, std::pair{v, u}}) {
    const State a = farthest(x, g.state(y));
    if (g.distance(a, farthest(y, a)) > apart) return true;
  }
  return false;
}

// The likeliest failure first. A motion's clearance-free stretch is what
// fails; w's known clearance certifies a stretch at w's end, so the key is
// w's displacement bound from p less its clearance. The clearance counts
// twice: of the weights 1, 2 and 4, 2 checked fewest states on bugtrap
// (the collision checks `rsec sparsify --profile` counts).
template <class Sc>
std::vector<VertexId> BasicContractibilityChecker<Sc>::checkOrder(const Roadmap& g, const VertexFacts& facts, const State& p,
                                                         std::span<const VertexId> to_connect,
                                                         std::optional<VertexId> suspect) const {
  constexpr double kClearanceWeight = 2.0;
  std::vector<std::pair<double, VertexId>> keyed;
  keyed.reserve(to_connect.size());
  for (VertexId w : to_connect) {
    const double uncertified =
        planner_.displacementBound(g.state(w), p) - kClearanceWeight * facts.knownClearance(w);
    keyed.emplace_back(w == suspect ? -std::numeric_limits<double>::infinity() : -uncertified, w);
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<VertexId> order;
  order.reserve(keyed.size());
  for (const auto& [_, w] : keyed) order.push_back(w);
  return order;
}

template <class Sc>
std::vector<VertexId> BasicContractibilityChecker<Sc>::toConnect(const Roadmap& g, const Candidate& c) {
  auto all = g.neighborUnion(c.u, c.v);
  if (c.p_is_u) std::erase_if(all, [&](VertexId w) { return g.hasEdge(c.u, w); });  // u's edges are valid already
  return all;
}

template <class Sc>
Verdict BasicContractibilityChecker<Sc>::check(const Roadmap& g, const VertexFacts& facts, const Candidate& c,
                                      CheckStats& stats, std::optional<VertexId> suspect) const {
  if (!driftHolds(g, c.u, facts.ancestor_radius[c.u], c.p, stats) ||
      !driftHolds(g, c.v, facts.ancestor_radius[c.v], c.p, stats)) {
    ++stats.drift_failures;
    return {CheckResult::DriftViolated, 0, {}, {}};
  }
  if (!c.p_is_u && !planner_.isValid(c.p)) {
    ++stats.point_failures;
    return {CheckResult::PointInvalid, 0, {}, {}};
  }
  Verdict verdict;
  if (relax_ == 0 && suspect && suspectBlocked(g, facts, c, *suspect)) {
    ++stats.motion_failures, ++stats.screen_refutations;
    verdict.result = CheckResult::MotionBlocked;
    verdict.blocker = suspect;
    return verdict;
  }
  const auto order = checkOrder(g, facts, c.p, toConnect(g, c), suspect);
  if (c.p_is_u) verdict.clearance_p = facts.knownClearance(c.u);
  if (relax_ > 0) return relaxedMotions(g, facts, c, order, verdict, stats);
  if (const auto i = firstBlocked(g, facts, c, order, verdict, stats)) {
    ++stats.motion_failures;
    verdict.result = CheckResult::MotionBlocked;
    verdict.blocker = order[*i];
  }
  return verdict;
}

// A retry's old blocker often blocks again: its screen alone, before the
// other motions are even ordered, refutes most retries.
template <class Sc>
bool BasicContractibilityChecker<Sc>::suspectBlocked(const Roadmap& g, const VertexFacts& facts, const Candidate& c,
                                            VertexId suspect) const {
  const bool needs_motion = c.p_is_u ? !g.hasEdge(c.u, suspect) && g.hasEdge(c.v, suspect)
                                     : g.hasEdge(c.u, suspect) || g.hasEdge(c.v, suspect);
  return needs_motion && !planner_.screenValid(g.state(suspect), facts.knownClearance(suspect), c.p, 0.0, 0,
                                               kScreenPasses.back()[1]);
}

// Each stage's answer is the lowest blocked motion in `order` it finds,
// the serial one at any thread count: a deterministic blocker, which the
// suspect and the changed re-insertion rule take.
template <class Sc>
std::optional<std::size_t> BasicContractibilityChecker<Sc>::firstBlocked(const Roadmap& g, const VertexFacts& facts,
                                                                const Candidate& c, std::span<const VertexId> order,
                                                                Verdict& verdict, CheckStats& stats) const {
  if (order.empty()) return std::nullopt;
  // Nearly every attempt on a dense roadmap is refused, most by a motion
  // blocked near its middle: plain checks of the first states of every
  // motion's bisection order refute it before the probe, p's clearance or
  // any certificate is paid for. The screened states are the motions' own,
  // so the answer is the same.
  for (const auto& pass : kScreenPasses)  // not a structured binding: clang 14 cannot capture one in a lambda
    if (const auto i = executor_.firstFailure(order.size(), [&, from = pass[0], to = pass[1]](
                                                                std::size_t i, const std::atomic<bool>& cancelled) {
          const VertexId w = order[i];
          return planner_.screenValid(g.state(w), facts.knownClearance(w), c.p, 0.0, from, to, &cancelled);
        })) {
      ++stats.screen_refutations;
      return i;
    }
  // The first motion fails most often: every worker helps refute it by
  // plain checks, and p's clearance pays only once it has passed.
  ++stats.motion_checks;
  const VertexId first = order[0];
  if (!planner_.probeValid(g.state(first), facts.knownClearance(first), c.p, verdict.clearance_p, executor_)) {
    stats.motions_skipped += order.size() - 1;
    return 0;
  }
  if (order.size() == 1) return std::nullopt;
  if (!c.p_is_u && planner_.certificates().enabled) {
    verdict.clearance_p = planner_.clearance(c.p);
    ++stats.point_clearances;
  }
  std::size_t started = 0;
  const auto i = executor_.firstFailure(
      order.size() - 1,
      [&](std::size_t i, const std::atomic<bool>& cancelled) {
        const VertexId w = order[1 + i];
        return planner_.motionValid(g.state(w), facts.knownClearance(w), c.p, verdict.clearance_p, &cancelled);
      },
      &started);
  stats.motion_checks += started;
  stats.motions_skipped += order.size() - 1 - started;
  return i ? std::optional(1 + *i) : std::nullopt;
}

// A relaxed check tolerates up to relax_ blocked motions, so it runs them
// all unless more fail; its verdict names no blocker (which failures it
// finds first depends on timing).
template <class Sc>
Verdict BasicContractibilityChecker<Sc>::relaxedMotions(const Roadmap& g, const VertexFacts& facts, const Candidate& c,
                                               std::span<const VertexId> order, Verdict& verdict,
                                               CheckStats& stats) const {
  std::vector<char> blocked(order.size(), 0);
  std::atomic<std::size_t> blocked_count{0};
  // True to go on: the motion to order[i] is valid, or may be left unjoined.
  const auto settle = [&](std::size_t i, bool valid) {
    if (valid) return true;
    blocked[i] = 1;
    return blocked_count.fetch_add(1) < relax_;
  };
  std::size_t started = 0;
  bool ok = true;
  if (!order.empty()) {
    const VertexId first = order[0];
    ok = settle(0, planner_.probeValid(g.state(first), facts.knownClearance(first), c.p, verdict.clearance_p, executor_));
    started = 1;
  }
  if (ok && order.size() > 1) {
    if (!c.p_is_u && planner_.certificates().enabled) {
      verdict.clearance_p = planner_.clearance(c.p);
      ++stats.point_clearances;
    }
    std::size_t rest = 0;
    ok = executor_.allOf(
        order.size() - 1,
        [&](std::size_t i, const std::atomic<bool>& cancelled) {
          const VertexId w = order[1 + i];
          return settle(1 + i, planner_.motionValid(g.state(w), facts.knownClearance(w), c.p, verdict.clearance_p,
                                                    &cancelled));
        },
        &rest);
    started += rest;
  }
  stats.motion_checks += started;
  stats.motions_skipped += order.size() - started;
  if (!ok) {
    ++stats.motion_failures;
    verdict.result = CheckResult::MotionBlocked;
    return verdict;
  }
  for (std::size_t i = 0; i < blocked.size(); ++i)
    if (blocked[i]) verdict.unjoined.push_back(order[i]);
  std::ranges::sort(verdict.unjoined);
  return verdict;
}

template class BasicContractibilityChecker<Scenario>;
template class BasicContractibilityChecker<RobotScenario>;

}  // namespace rsec
