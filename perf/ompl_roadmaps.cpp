// Side by side with OMPL: what og::PRMstar builds on each scenario, with its
// phases by time as solve() runs them, and with them by collision checks
// as `rsec generate --generator ompl` runs them. Prints a Markdown
// table: edges, average degree, the expansion's vertices, and how the
// collision checks split between the phases (growth per expansion check).
//   ompl_roadmaps [--vertices N] [--runs R] scenario...
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "rsec/core/ompl/ompl_prm_star.h"
#include "rsec/io/scenario_file.h"

namespace {

void row(const std::string& scenario, const char* phases, const rsec::Roadmap& g, const rsec::OmplPrmStarStats& st) {
  std::printf("| %s | %s | %zu | %zu | %.1f | %zu | %.2f | %.1f |\n", scenario.c_str(), phases, g.vertexCount(),
              g.edgeCount(), 2.0 * static_cast<double>(g.edgeCount()) / static_cast<double>(g.vertexCount()),
              st.expanded_vertices, static_cast<double>(st.growth_checks) / static_cast<double>(st.expansion_checks),
              st.seconds);
}

}  // namespace

int main(int argc, char** argv) {
  rsec::OmplPrmStarSettings settings;
  settings.vertices = 5000;
  unsigned runs = 1;
  std::vector<std::string> scenarios;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--vertices") && i + 1 < argc) settings.vertices = std::stoul(argv[++i]);
    else if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = static_cast<unsigned>(std::stoul(argv[++i]));
    else scenarios.emplace_back(argv[i]);
  }
  if (scenarios.empty()) scenarios = {"easy", "cubicles", "bugtrap", "alpha"};
  std::printf("| scenario | phases | vertices | edges | degree | from expansion | growth / expansion checks | s |\n"
              "|---|---|---|---|---|---|---|---|\n");
  for (const auto& name : scenarios) {
    const rsec::Scenario scenario = rsec::loadScenario(name);
    for (unsigned r = 0; r < runs; ++r) {
      settings.seed = 1 + r;
      for (bool timed : {true, false}) {
        settings.timed = timed;
        rsec::OmplPrmStarStats st;
        const rsec::Roadmap g = rsec::omplPrmStarRoadmap(scenario, settings, &st);
        row(name, timed ? "time (solve())" : "checks (rsec)", g, st);
      }
    }
  }
}
