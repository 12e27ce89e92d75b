#pragma once
// Why a query gets no path, in the words `rsec plan` and the Python module
// both use: an end outside the bounds or in collision (naming what collides
// with what), or no connection through the roadmap.
#include <string>

#include "rsec/core/world/scenario.h"

namespace rsec::app {

inline constexpr const char* kNoPathReason = "no path: an end joins no vertex, or they join different components";

// Why the state `end` ("the start") cannot be planned from; empty when it can.
template <class Sc>
std::string invalidEnd(const Sc& s, const typename Sc::State& q, const char* end) {
  if (!s.space.inBounds(q)) return std::string(end) + " is outside the scenario's bounds";
  if (const std::string why = s.world->whyInvalid(q); !why.empty()) return std::string(end) + " is in collision (" + why + ")";
  return {};
}

// Whether the scenario has a start and goal of its own to plan between (a
// robot's .cfg without a query has none).
inline bool hasOwnQuery(const Scenario&) { return true; }
inline bool hasOwnQuery(const RobotScenario& s) { return s.has_query; }

// The first end that cannot be planned from, else empty.
template <class Sc, class Query>
std::string invalidQuery(const Sc& s, const Query& q) {
  const std::string start = invalidEnd(s, q.start, "the start");
  return start.empty() ? invalidEnd(s, q.goal, "the goal") : start;
}

}  // namespace rsec::app
