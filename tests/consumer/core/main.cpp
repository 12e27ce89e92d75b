// rsec::core alone: a world of boxes made in code (no mesh files), a PRM*
// roadmap built serially, RSEC on it, the result checked.
#include <cstdio>
#include <memory>

#include "rsec/core/base/executor.h"
#include "rsec/core/prm/prm_star.h"
#include "rsec/core/graph/roadmap_check.h"
#include "rsec/core/contraction/rsec.h"

int main() {
  const rsec::Bounds bounds{{-10, -10, -10}, {10, 10, 10}};
  rsec::TriangleMesh walls = rsec::makeBox({-0.5, -10, -10}, {0.5, -2, 10});
  walls.append(rsec::makeBox({-0.5, 2, -10}, {0.5, 10, 10}));
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.3);
  const rsec::Scenario scenario{"boxes", "", 1, rsec::SE3Space(bounds),
                                std::make_unique<rsec::CollisionWorld>(rsec::makeBox(-half, half), walls, bounds),
                                rsec::State{}, rsec::State{}};
  const rsec::SerialExecutor executor;
  rsec::PrmSettings prm;
  prm.vertices = 200;
  const rsec::Roadmap original = rsec::PrmStar(scenario, prm, executor).build();
  rsec::RsecSettings settings;
  settings.drift = 0.1;
  rsec::Rsec sparsifier(scenario, settings, executor);
  const rsec::Roadmap sparse = sparsifier.run(original);
  const auto problems = rsec::checkRoadmap(scenario, sparse, executor, {true, settings.drift * bounds.diagonal()});
  std::printf("consumer (core alone): boxes, |V| %zu -> %zu, |E| %zu -> %zu, %zu problems\n", original.vertexCount(),
              sparse.vertexCount(), original.edgeCount(), sparse.edgeCount(), problems.size());
  return problems.empty() && sparse.vertexCount() < original.vertexCount() ? 0 : 1;
}
