// The speculation window: attempts come out in queue order, an evaluation
// made ahead of its commit is used unless a commit since changed an end's
// neighbourhood (then it is made again and counted as thrown away), and the
// window grows while little is thrown away.
#include <gtest/gtest.h>

#include "rsec/core/contraction/detail/speculation_window.h"
#include "rsec/core/graph/roadmap.h"

namespace rsec {
namespace {

using Edge = std::pair<VertexId, VertexId>;

TEST(SpeculationWindow, CommitsInQueueOrderAndReevaluatesWhatAChangeTouched) {
  Roadmap g{SE3Metric()};
  for (int i = 0; i < 6; ++i) g.addVertex(State{Eigen::Vector3d(i, 0, 0), Eigen::Quaterniond::Identity()});
  EdgeQueue queue(Reinsertion::Paper, 0);
  const std::vector<std::pair<VertexId, VertexId>> edges{{0, 1}, {2, 3}, {4, 5}, {1, 2}};
  for (std::size_t i = 0; i < edges.size(); ++i) {
    g.addEdge(edges[i].first, edges[i].second);
    queue.push(edges[i].first, edges[i].second, static_cast<double>(i));
  }
  int evaluations = 0;
  const SerialExecutor serial;
  // Each evaluation reports enough motion checks to end an epoch, so the
  // window doubles after each one that wastes nothing.
  BasicSpeculationWindow<State> window(4, serial, [&](BasicAttempt<State>& a) {
    ++evaluations;
    a.stats.motion_checks = 5000;
  });
  const auto next = [&] {
    const auto* a = window.next(queue, g);
    return a ? Edge(a->entry.u, a->entry.v) : Edge(kNoVertex, kNoVertex);
  };
  EXPECT_EQ(next(), Edge(0, 1));
  EXPECT_EQ(evaluations, 1);  // a window of one
  window.committed({});
  EXPECT_EQ(next(), Edge(2, 3));
  EXPECT_EQ(evaluations, 3);  // (2, 3) and, ahead of its commit, (4, 5)
  window.committed(std::vector<VertexId>{4});  // a commit that changed vertex 4's neighbourhood
  EXPECT_EQ(next(), Edge(4, 5));
  EXPECT_EQ(evaluations, 5);  // (4, 5) again, and (1, 2) ahead
  EXPECT_EQ(window.wastedEvaluations(), 1u);
  window.committed({});
  EXPECT_EQ(next(), Edge(1, 2));
  EXPECT_EQ(evaluations, 5);  // evaluated ahead and still valid: used as it is
  window.committed({});
  EXPECT_EQ(next().first, kNoVertex);
}

}  // namespace
}  // namespace rsec
