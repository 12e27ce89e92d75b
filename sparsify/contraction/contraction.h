#pragma once
// What every contracting method (rsec, relaxed, hybrid) shares: RSEC's
// loop parameters, declared once over any S that derives from RsecSettings,
// and the loop's run with its figures.
#include <iterator>
#include <vector>

#include "rsec/core/contraction/rsec.h"
#include "rsec/sparsify/method.h"

namespace rsec::sparsify::contraction {

template <typename S>
std::vector<ParamOf<S>> params() {
  std::vector<ParamOf<S>> p;
  p.push_back(param<S, &RsecSettings::drift>(
                  "drift", "Drift bound as a share of the workspace bounding-box diagonal (the paper's tables: 0.01 "
                           "... 0.16, see results/README.md)")
                  .shortOption("-d")
                  .within(Range::between(0, 1, true, false)));
  p.push_back(param<S, &RsecSettings::order>(
      "heuristic", "Edge order (the paper's heuristic): " + edgeOrderChoices()));
  p.push_back(param<S, &RsecSettings::point>("point", "Contraction point: " + contractionPointChoices()));
  p.push_back(param<S, &RsecSettings::reinsert>(
      "reinsert", "When a failed edge is tried again. paper: whenever a contraction changes an end's neighbours "
                  "(the paper's rule); changed: when the neighbour whose motion refused it is contracted away, and "
                  "besides for --redraws retries with a new random point; off: never"));
  p.push_back(param<S, &RsecSettings::redraws>(
                  "redraws", "--reinsert changed: retries an edge gets while what refused it stands (each draws a "
                             "new random point; none with a midpoint or endpoint contraction point)")
                  .recordedWhen([](const S& s) { return s.reinsert == Reinsertion::Changed; }));
  p.push_back(param<S, &RsecSettings::seed>("seed", "Seed of the random contraction points"));
  p.push_back(param<S, &RsecSettings::max_stretch>(
                  "max_stretch", "Stretch guard: a contraction is accepted only if every two of the new vertex's "
                                 "neighbours a and b are then joined by a path of at most this times |ab| (their "
                                 "straight-line distance), or no longer than before when they already were not "
                                 "(default: no guard)")
                  .within(Range::atLeast(1)));
  p.push_back(param<S, &RsecSettings::target_compression>("target_compression",
                                                           "Stop once this compression factor is reached")
                  .within(Range::atLeast(1)));
  p.push_back(param<S, &RsecSettings::max_seconds>("max_seconds", "Stop contracting after this many seconds")
                  .within(Range::above(0)));
  p.push_back(param<S, &RsecSettings::window>(
                  "window", "Attempts evaluated ahead of the commit (default: 8 per thread, 1 with one thread); any "
                            "size gives the same roadmap",
                  false)
                  .within(Range::atLeast(1)));
  p.push_back(param<S, &RsecSettings::certificates>(
      "certificates", "Safety certificates: skip motion states that a known clearance proves valid (the same "
                      "answers, fewer collision checks). auto: on where a distance query is cheap enough",
      false));
  return p;
}

template <typename S>
std::vector<ParamOf<S>> operator+(std::vector<ParamOf<S>> a, std::vector<ParamOf<S>> b) {
  a.insert(a.end(), std::make_move_iterator(b.begin()), std::make_move_iterator(b.end()));
  return a;
}

// The loop's output with its figures.
template <class G>
BasicResult<G> result(G g, const RsecStats& st) {
  BasicResult<G> out{std::move(g)};
  out.stats = figuresOf(st);
  out.collision_checks = st.collision_checks, out.distance_queries = st.distance_queries;
  return out;
}

// RSEC's loop under S's settings, in the scenario's kind.
template <typename S, class Sc>
BasicResult<typename Sc::Roadmap> run(const S& s, typename Sc::Roadmap g, const BasicRunContext<Sc>& c) {
  BasicRsec<Sc> rsec(c.scenario, s, c.executor);
  auto sparse = rsec.run(std::move(g), c.progress, c.observe);
  return result(std::move(sparse), rsec.stats());
}

}  // namespace rsec::sparsify::contraction
