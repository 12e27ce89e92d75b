// Sparsification through the installed headers and libraries, as another
// planner would use rsec: a small PRM* roadmap on the built-in "easy"
// scenario, then the registry's methods by name (rsec, and the spanner
// baseline), each result checked.
#include <cstdio>

#include "rsec/core/prm/prm_star.h"
#include "rsec/core/graph/roadmap_check.h"
#include "rsec/io/scenario_file.h"
#include "rsec/parallel/tbb_executor.h"
#include "rsec/sparsify/registry.h"

int main() {
  const rsec::Scenario scenario = rsec::loadScenario("easy");
  const rsec::TbbExecutor executor;
  rsec::PrmSettings prm = rsec::PrmSettings::preset("quick", 300, std::nullopt);
  const rsec::Roadmap original = rsec::PrmStar(scenario, prm, executor).build();
  int failures = 0;
  for (const char* name : {"rsec", "spanner"}) {
    const rsec::sparsify::Method& method = rsec::sparsify::methodNamed(name);
    rsec::sparsify::Settings settings = method.defaults();
    if (method.has("drift")) method.set(settings, "drift", "0.08");
    const auto out = method.run(settings, original, {scenario, executor});
    const auto problems = rsec::checkRoadmap(scenario, out.roadmap, executor);
    std::printf("consumer: %s on easy, |V| %zu -> %zu, |E| %zu -> %zu, %zu problems\n", name, original.vertexCount(),
                out.roadmap.vertexCount(), original.edgeCount(), out.roadmap.edgeCount(), problems.size());
    failures += !problems.empty() || out.roadmap.edgeCount() >= original.edgeCount();
  }
  return failures == 0 ? 0 : 1;
}
