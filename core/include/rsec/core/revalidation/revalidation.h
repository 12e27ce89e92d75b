#pragma once
// A stored roadmap in another scene of the same robot: every vertex and edge
// checked there (findDefects, in parallel, with certificates), what the scene
// forbids taken out, and optionally the original vertices it allows brought
// back from the provenance. What the old scene allowed and the new one
// forbids is counted, so a user sees what the change cost.
#include <cstddef>

#include "rsec/core/base/executor.h"
#include "rsec/core/graph/roadmap.h"
#include "rsec/core/motion/local_planner.h"

namespace rsec {

struct RevalidationSettings {
  // Bring back the valid originals of the vertices the scene forbids (see revalidate).
  bool repair = false;
  CertificatePolicy certificates{};
};

struct RevalidationFigures {
  std::size_t vertices = 0, edges = 0;              // of the roadmap given
  std::size_t lost_vertices = 0;                    // out of the scene's bounds or in collision
  std::size_t blocked_edges = 0;                    // between kept vertices, motion in collision
  std::size_t lost_edges = 0;                       // every edge gone: blocked, or at a lost vertex
  std::size_t lost_originals = 0;                   // originals no kept or restored vertex holds
  std::size_t restored_vertices = 0, restored_edges = 0;  // by the repair
  std::size_t components_before = 0, components_after = 0;
  double largest_component_before = 0, largest_component_after = 0;  // its share of the vertices
  CheckCounts checks;
};

template <class G>
struct BasicRevalidated {
  G roadmap;  // compacted; its originals are those still held, renumbered in order
  RevalidationFigures figures;
};

// The roadmap as the scene allows it. With repair, each original vertex of
// a lost vertex whose state the scene allows comes back as a vertex of its
// own, joined (where the motion is valid) to the lost vertex's kept
// neighbours and to the other originals restored around it: each is within
// the drift bound of where the lost vertex stood, so the sparse roadmap
// keeps its coverage there. In the roadmap's own scene the answer is the
// roadmap itself (compacted). Sc: Scenario or RobotScenario.
template <class Sc>
BasicRevalidated<typename Sc::Roadmap> revalidate(const Sc& scene, const typename Sc::Roadmap& g,
                                                  const Executor& executor, const RevalidationSettings& settings = {},
                                                  const ProgressFn& progress = {});

}  // namespace rsec
