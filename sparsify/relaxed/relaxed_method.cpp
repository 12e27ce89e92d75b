// The relaxed contraction (core/contraction/rsec_settings.h): RSEC whose contractions
// may leave blocked neighbours unjoined.
#include "contraction/contraction.h"
#include "methods.h"

namespace rsec::sparsify {

Method relaxedMethod() {
  using contraction::operator+;
  return Method(MethodSpec<RelaxedSettings>{
      .name = "relaxed",
      .summary = "rsec whose contractions may leave up to --relax blocked neighbours unjoined",
      .vertices = VertexKind::Contracts,
      .params = contraction::params<RelaxedSettings>() +
                std::vector{param<RelaxedSettings, &RsecSettings::relax>(
                                "relax", "A contraction may leave up to this many neighbours of u and v unjoined to "
                                         "the new vertex (when its motion is blocked), if each still reaches it "
                                         "within --relax-stretch of its old distance")
                                .within(Range::atLeast(1)),
                            param<RelaxedSettings, &RsecSettings::relax_stretch>(
                                "relax_stretch", "How much longer an unjoined neighbour's shortest path to the new "
                                                 "vertex may be than its old one to u or v")
                                .within(Range::atLeast(1))},
      .run = contraction::run<RelaxedSettings, Scenario>,
      .run_joint = contraction::run<RelaxedSettings, RobotScenario>});
}

}  // namespace rsec::sparsify
