// The answers that performance work must keep: safety certificates change no
// roadmap (PRM* and RSEC, on every built-in scenario), and RSEC's roadmaps on
// the built-ins are those recorded here (structure digests): a faster loop
// that decides anything differently fails this test.
#include <gtest/gtest.h>

#include <map>

#include "roadmaps.h"
#include "rsec/core/prm/prm_star.h"
#include "rsec/core/graph/roadmap_check.h"
#include "rsec/core/contraction/rsec.h"
#include "rsec/io/scenario_file.h"
#include "rsec/parallel/tbb_executor.h"

namespace rsec {
namespace {

const TbbExecutor kTbb;

Roadmap prm(const Scenario& s, CertificateMode mode) {
  PrmSettings st;
  st.vertices = 400;
  st.certificates = mode;
  return PrmStar(s, st, kTbb).build();
}

Roadmap rsec(const Scenario& s, const Roadmap& g, double drift, CertificateMode mode) {
  RsecSettings st;
  st.drift = drift;
  st.certificates = mode;
  return Rsec(s, st, kTbb).run(g);
}

class Answers : public ::testing::TestWithParam<const char*> {};

TEST_P(Answers, CertificatesChangeNoRoadmap) {
  const Scenario s = loadScenario(GetParam());
  const Roadmap off = prm(s, CertificateMode::Off);
  test::expectIdentical(off, prm(s, CertificateMode::On));
  for (double drift : {0.04, 0.16}) {
    SCOPED_TRACE(drift);
    const Roadmap sparse = rsec(s, off, drift, CertificateMode::On);
    test::expectIdentical(rsec(s, off, drift, CertificateMode::Off), sparse);
    const auto problems = checkRoadmap(s, sparse, kTbb, {true, drift * s.diagonal()});
    EXPECT_TRUE(problems.empty()) << problems.front();
  }
}

// Recorded when the speculation window came (counter-based contraction
// points); any thread count, window or certificate mode must give them. PRM*
// has no such record: its own tests compare it with OMPL's semantics.
TEST_P(Answers, RsecRoadmapsAreTheRecordedOnes) {
  const std::map<std::pair<std::string, double>, std::uint64_t> recorded{
      {{"easy", 0.04}, 9741138471724689467ULL},    {{"easy", 0.16}, 15446960899426290960ULL},
      {{"cubicles", 0.04}, 5655769879708293206ULL}, {{"cubicles", 0.16}, 11792198958193329060ULL},
      {{"bugtrap", 0.04}, 14546142026607295013ULL},  {{"bugtrap", 0.16}, 17702699608284207877ULL},
      {{"alpha", 0.04}, 10439042011116943079ULL},     {{"alpha", 0.16}, 12691519998851887387ULL}};
  const Scenario s = loadScenario(GetParam());
  const Roadmap g = prm(s, CertificateMode::Auto);
  for (double drift : {0.04, 0.16}) {
    const std::uint64_t digest = test::structureDigest(rsec(s, g, drift, CertificateMode::Auto));
    EXPECT_EQ(digest, recorded.at({GetParam(), drift})) << GetParam() << " at drift " << drift;
  }
}

INSTANTIATE_TEST_SUITE_P(BuiltIns, Answers, ::testing::Values("easy", "cubicles", "bugtrap", "alpha"));

}  // namespace
}  // namespace rsec
