// A method from outside rsec's tree, as a user would add one: this file
// alone, registered when the program starts. Linked into the command line
// and the Python module (tests/sparsify/CMakeLists.txt) with nothing else
// changed, it runs through sparsify, evaluate, the batch and Python
// (toy_method_test.sh): no method is special-cased outside its folder.
//
// longest_dropped: every edge longer than `share` times the longest goes.
#include <algorithm>
#include <vector>

#include "rsec/sparsify/registry.h"

namespace {

using namespace rsec::sparsify;

struct ToySettings {
  double share = 0.5;
  void validate() const {}
};

template <class Sc>
BasicResult<typename Sc::Roadmap> dropLongest(const ToySettings& s, typename Sc::Roadmap g,
                                              const BasicRunContext<Sc>&) {
  double longest = 0;
  g.forEachEdge([&](rsec::VertexId, rsec::VertexId, double w) { longest = std::max(longest, w); });
  std::vector<std::pair<rsec::VertexId, rsec::VertexId>> dropped;
  g.forEachEdge([&](rsec::VertexId u, rsec::VertexId v, double w) {
    if (w > s.share * longest) dropped.emplace_back(u, v);
  });
  for (const auto& [u, v] : dropped) g.removeEdge(u, v);
  BasicResult<typename Sc::Roadmap> out{.roadmap = std::move(g)};
  out.stats.values.emplace_back("dropped_edges", std::uint64_t{dropped.size()});
  return out;
}

const bool kRegistered = [] {
  registerMethod(Method(MethodSpec<ToySettings>{
      .name = "longest_dropped",
      .summary = "a toy: every edge longer than --share times the longest goes",
      .vertices = VertexKind::Keeps,
      .params = {param<ToySettings, &ToySettings::share>("share", "Edges longer than this share of the longest go")
                     .within(Range::between(0, 1, true, false))},
      .run = dropLongest<rsec::Scenario>,
      .run_joint = dropLongest<rsec::RobotScenario>}));
  return true;
}();

}  // namespace
