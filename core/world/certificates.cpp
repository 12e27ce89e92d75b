#include "rsec/core/world/certificates.h"

#include <algorithm>

#include "rsec/core/base/enum_names.h"
#include "rsec/core/world/scenario.h"
#include "rsec/core/base/stopwatch.h"

namespace rsec {

namespace {

constexpr NameTable<CertificateMode, 3> kModes{
    {{CertificateMode::Auto, "auto"}, {CertificateMode::On, "on"}, {CertificateMode::Off, "off"}}};

constexpr std::size_t kCalibrationStates = 48;
constexpr std::size_t kMaxSamples = 20000;

// The median, over consecutive pairs of the states, of how many segments of
// the motion between them a's clearance covers: below 1 a certificate
// certifies no state of a typical motion.
template <class Sc>
double medianCoverage(const Sc& scenario, const std::vector<typename Sc::State>& states,
                      const std::vector<double>& clearances) {
  std::vector<double> coverage;
  for (std::size_t i = 0; i + 1 < states.size(); ++i) {
    const auto& a = states[i];
    const auto& b = states[i + 1];
    const double step = scenario.world->displacementBound(a, b) / scenario.space.validSegmentCount(a, b);
    coverage.push_back(step > 0 ? clearances[i] / step : 0.0);
  }
  if (coverage.empty()) return 0;
  std::nth_element(coverage.begin(), coverage.begin() + coverage.size() / 2, coverage.end());
  return coverage[coverage.size() / 2];
}

template <typename F>
double secondsOf(F&& f) {
  const Stopwatch clock;
  f();
  return clock.seconds();
}

}  // namespace

template <class Sc>
CertificatePolicy calibrateCertificates(const Sc& scenario, CertificateMode mode, double slack) {
  if (mode == CertificateMode::Off) return {};
  Rng rng(mixBits(0xce47));
  std::vector<typename Sc::State> states;
  for (std::size_t i = 0; i < kMaxSamples && states.size() < kCalibrationStates; ++i) {
    const auto s = scenario.space.sampleUniform(rng);
    if (scenario.world->isValid(s)) states.push_back(s);
  }
  if (states.empty()) return {};
  constexpr int kCheckRounds = 8;  // checks are fast: repeat them for a steadier time
  [[maybe_unused]] volatile bool valid = false;  // volatile: the timed calls are not optimised away
  const double check = std::max(secondsOf([&] {
                                  for (int r = 0; r < kCheckRounds; ++r)
                                    for (const auto& s : states) valid = scenario.world->isValid(s);
                                }) / kCheckRounds,
                                1e-9);
  std::vector<double> clearances(states.size());
  const double distance = secondsOf([&] {
    for (std::size_t i = 0; i < states.size(); ++i) clearances[i] = scenario.world->clearanceLowerBound(states[i], slack);
  });
  CertificatePolicy p;
  p.slack = slack;
  p.cost_ratio = distance / check;
  p.coverage = medianCoverage(scenario, states, clearances);
  p.enabled = mode == CertificateMode::On || (p.cost_ratio <= kAutoMaxCostRatio && p.coverage >= kAutoMinCoverage);
  return p;
}

template CertificatePolicy calibrateCertificates(const Scenario&, CertificateMode, double);
template CertificatePolicy calibrateCertificates(const RobotScenario&, CertificateMode, double);

std::string toString(CertificateMode m) { return nameOf(kModes, m); }
CertificateMode parseCertificateMode(const std::string& s) { return parseName(kModes, s, "certificates"); }
std::vector<std::string> certificateModeNames() { return namesOf(kModes); }

}  // namespace rsec
