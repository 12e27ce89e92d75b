#include "rsec/core/certificates.h"

#include <algorithm>

#include "rsec/core/enum_names.h"
#include "rsec/core/scenario.h"
#include "rsec/core/stopwatch.h"

namespace rsec {

namespace {

constexpr NameTable<CertificateMode, 3> kModes{
    {{CertificateMode::Auto, "auto"}, {CertificateMode::On, "on"}, {CertificateMode::Off, "off"}}};

constexpr std::size_t kCalibrationStates = 48;
constexpr std::size_t kMaxSamples = 20000;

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
  volatile bool valid = false;  // volatile: the timed calls are not optimised away
  volatile double clearance = 0;
  const double check = std::max(secondsOf([&] {
                                  for (int r = 0; r < kCheckRounds; ++r)
                                    for (const auto& s : states) valid = scenario.world->isValid(s);
                                }) / kCheckRounds,
                                1e-9);
  const double distance = secondsOf([&] {
    for (const auto& s : states) clearance = scenario.world->clearanceLowerBound(s, slack);
  });
  CertificatePolicy p;
  p.slack = slack;
  p.cost_ratio = distance / check;
  p.enabled = mode == CertificateMode::On || p.cost_ratio <= kAutoMaxCostRatio;
  return p;
}

template CertificatePolicy calibrateCertificates(const Scenario&, CertificateMode, double);
template CertificatePolicy calibrateCertificates(const RobotScenario&, CertificateMode, double);

std::string toString(CertificateMode m) { return nameOf(kModes, m); }
CertificateMode parseCertificateMode(const std::string& s) { return parseName(kModes, s, "certificates"); }
std::vector<std::string> certificateModeNames() { return namesOf(kModes); }

}  // namespace rsec
