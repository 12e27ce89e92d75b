// The paper's Table I on a robot arm in its joint space (issue 31), until
// `rsec batch` takes robot scenarios: per run r (seed 1 + r), a PRM*
// roadmap, RSEC (deg_sum) at each drift bound and SPANNER at each k, each
// evaluated on the run's queries against the roadmap it came from, as the
// batch's normal setting does (its drifts, k values, 150 queries, 1,000
// connectivity samples; and d = 0.32, as a 7-dimensional roadmap is sparse
// at the paper's bounds). Prints one line per job, then the table.
// Usage: arm_table [SCENARIO] [RUNS] [VERTICES]   (panda_shelf 5 5000)
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "rsec/core/evaluation.h"
#include "rsec/core/prm_star.h"
#include "rsec/core/rsec.h"
#include "rsec/core/spanner.h"
#include "rsec/core/stopwatch.h"
#include "rsec/io/scenario_file.h"
#include "rsec/parallel/tbb_executor.h"

namespace rsec {
namespace {

constexpr double kDrifts[] = {0.01, 0.02, 0.04, 0.08, 0.16, 0.32};  // the paper's, and 0.32 beyond it
constexpr unsigned kSpannerKs[] = {2, 3, 4, 6, 8};
constexpr std::size_t kQueries = 150, kSamples = 1000;

struct Cell {
  std::vector<double> compression, degradation, connectivity, seconds;
};

void add(Cell& c, const Comparison& cmp, const RoadmapEvaluation& sparse, double seconds) {
  c.compression.push_back(cmp.compression), c.degradation.push_back(cmp.path_degradation);
  c.connectivity.push_back(sparse.connectivity), c.seconds.push_back(seconds);
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / static_cast<double>(v.size());
}
double lowest(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
double highest(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

int run(const std::string& name, int runs, std::size_t vertices) {
  const RobotScenario scenario = loadRobotScenario(name);
  const TbbExecutor executor;
  std::map<std::string, Cell> table;
  for (int r = 0; r < runs; ++r) {
    const std::uint64_t seed = 1 + static_cast<std::uint64_t>(r);
    PrmSettings prm;
    prm.vertices = vertices;
    prm.seed = seed;
    JointPrmStar builder(scenario, prm, executor);
    const JointRoadmap original = builder.build();
    const auto queries = drawQueries(scenario, kQueries, seed);
    const auto samples = drawConnectivitySamples(scenario, kSamples, seed);
    const RoadmapEvaluation base = evaluateRoadmap(scenario, original, queries, samples, executor);
    std::printf("run %d: PRM* %zu vertices, %zu edges, %.1f s; answered %.3f, connectivity %.3f\n", r,
                original.vertexCount(), original.edgeCount(), builder.stats().seconds, base.answered_share,
                base.connectivity);
    const auto job = [&](const std::string& label, const JointRoadmap& sparse, double seconds) {
      const RoadmapEvaluation e = evaluateRoadmap(scenario, sparse, queries, samples, executor);
      const Comparison c = compare(base, e);
      add(table[label], c, e, seconds);
      std::printf("run %d %-14s |V| %5zu |E| %7zu compression %7.2f path %.4f connectivity %.3f %7.1f s\n", r,
                  label.c_str(), sparse.vertexCount(), sparse.edgeCount(), c.compression, c.path_degradation,
                  e.connectivity, seconds);
      std::fflush(stdout);
    };
    for (double d : kDrifts) {
      RsecSettings st;
      st.drift = d;
      st.seed = seed;
      JointRsec rsec(scenario, st, executor);
      const JointRoadmap sparse = rsec.run(original);
      char label[32];
      std::snprintf(label, sizeof label, "RSEC d=%.2f", d);
      job(label, sparse, rsec.stats().seconds);
    }
    for (unsigned k : kSpannerKs) {
      const Stopwatch clock;
      const JointRoadmap sparse = baswanaSenSpanner(original, SpannerSettings{k, seed});
      job("SPANNER k=" + std::to_string(k), sparse, clock.seconds());
    }
  }
  std::printf("\n| %s, %d runs | compression (min-max) | path length (min-max) | connectivity | seconds |\n",
              scenario.name.c_str(), runs);
  std::printf("| --- | --- | --- | --- | --- |\n");
  for (const auto& [label, c] : table)
    std::printf("| %s | %.1f (%.1f-%.1f) | %.2f %% (%.2f-%.2f) | %.3f | %.1f |\n", label.c_str(), mean(c.compression),
                lowest(c.compression), highest(c.compression), 100 * mean(c.degradation), 100 * lowest(c.degradation),
                100 * highest(c.degradation), mean(c.connectivity), mean(c.seconds));
  return 0;
}

}  // namespace
}  // namespace rsec

int main(int argc, char** argv) {
  const std::string name = argc > 1 ? argv[1] : "panda_shelf";
  const int runs = argc > 2 ? std::stoi(argv[2]) : 5;
  const std::size_t vertices = argc > 3 ? std::stoul(argv[3]) : 5000;
  return rsec::run(name, runs, vertices);
}
