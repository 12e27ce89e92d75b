// One sparsification through the installed headers and libraries: a small
// PRM* roadmap on the built-in "easy" scenario, RSEC on it, the result checked.
#include <cstdio>

#include "rsec/core/prm_star.h"
#include "rsec/core/roadmap_check.h"
#include "rsec/core/rsec.h"
#include "rsec/io/scenario_file.h"
#include "rsec/parallel/tbb_executor.h"

int main() {
  const rsec::Scenario scenario = rsec::loadScenario("easy");
  const rsec::TbbExecutor executor;
  rsec::PrmSettings prm = rsec::PrmSettings::preset("quick", 300, std::nullopt);
  const rsec::Roadmap original = rsec::PrmStar(scenario, prm, executor).build();
  rsec::Rsec sparsifier(scenario, rsec::RsecSettings{}, executor);
  const rsec::Roadmap sparse = sparsifier.run(original);
  const auto problems = rsec::checkRoadmap(scenario, sparse, executor);
  std::printf("consumer: easy, |V| %zu -> %zu, |E| %zu -> %zu, %zu problems\n", original.vertexCount(),
              sparse.vertexCount(), original.edgeCount(), sparse.edgeCount(), problems.size());
  return problems.empty() && sparse.vertexCount() < original.vertexCount() ? 0 : 1;
}
