#pragma once
// A global stretch bound as a final stage after any contracting method:
// every two remaining vertices a and b must be joined within `stretch`
// times their distance through the original roadmap, each joined to it as a
// query is (evaluation.h: its k nearest vertices by valid motions). A contraction's own
// stretch guard bounds each neighbour pair at the moment of that contraction;
// later contractions compound, so the bound is checked once more over every
// pair of the result, and repaired: by the direct motion a–b when the local
// planner validates it, else by bringing back the original roadmap's
// vertices along the shortest original path between them. Pairs are taken
// shortest first (as the greedy spanner does), over passes until every pair
// holds or a pass repairs nothing.
//
// Vertex pairs do not bound short queries, whose ends join vertices far from
// each other. With training queries, random query pairs drawn from the
// repair's own seed (never the evaluation's: drawTrainingQueries), each
// query still beyond the bound after the pairs (or no longer answered) gets
// the original roadmap's vertices along its original path back, shortest
// query first, anchored to the vertices that held them, over passes.
#include <cstddef>
#include <cstdint>

#include "rsec/core/base/executor.h"
#include "rsec/core/graph/roadmap.h"
#include "rsec/core/world/scenario.h"

namespace rsec {

struct StretchRepairSettings {
  double stretch = 1.5;    // t >= 1
  unsigned max_passes = 4;
  std::size_t training_queries = 0;  // none: vertex pairs only
  std::uint64_t seed = 1;            // of the training queries
  void validate() const;   // throws SettingsError naming the field
};

struct StretchRepairStats {
  std::size_t pairs = 0;             // vertex pairs checked in a pass
  std::size_t violations = 0;        // pairs beyond the bound before the repair
  std::size_t direct_edges = 0;      // repaired by their own motion
  std::size_t restored_vertices = 0, restored_edges = 0;  // original path pieces brought back
  std::size_t unrepaired = 0;        // pairs still beyond the bound at the end
  // Training queries: beyond the bound after the pairs, mended, and still beyond at the end.
  std::size_t query_violations = 0, queries_repaired = 0, queries_unrepaired = 0;
  std::uint64_t collision_checks = 0;
  unsigned passes = 0;
  double seconds = 0;

  template <class F>
  void forEachFigure(F&& f) const {
    f("pairs", pairs), f("violations", violations), f("direct_edges", direct_edges);
    f("restored_vertices", restored_vertices), f("restored_edges", restored_edges), f("unrepaired", unrepaired);
    f("query_violations", query_violations), f("queries_repaired", queries_repaired);
    f("queries_unrepaired", queries_unrepaired), f("passes", passes), f("seconds", seconds);
  }
};

// Restored vertices are the original's, each its own ancestor (`original`'s
// vertex ids are `sparse`'s ancestor ids, as PRM* and a contracting method
// leave them). Memory: a distance per pair of `sparse`'s vertices.
// Sc: Scenario or RobotScenario.
template <class Sc>
typename Sc::Roadmap repairStretch(const Sc& scenario, const typename Sc::Roadmap& original, typename Sc::Roadmap sparse,
                                   const Executor& executor, const StretchRepairSettings& settings,
                                   StretchRepairStats* stats = nullptr);

}  // namespace rsec
