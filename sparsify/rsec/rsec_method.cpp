// RSEC, the paper's Algorithm 3 (core/contraction/rsec.h).
#include "contraction/contraction.h"
#include "methods.h"

namespace rsec::sparsify {

Method rsecMethod() {
  return Method(MethodSpec<RsecSettings>{.name = "rsec",
                                         .summary = "edge contraction (the paper's Algorithm 3)",
                                         .vertices = VertexKind::Contracts,
                                         .params = contraction::params<RsecSettings>(),
                                         .run = contraction::run<RsecSettings, Scenario>,
                                         .run_joint = contraction::run<RsecSettings, RobotScenario>});
}

}  // namespace rsec::sparsify
