#pragma once
// When safety certificates are used (see local_planner.h). A clearance query
// costs many collision checks, how many depends on the meshes, so `auto`
// measures both costs on the scenario at start-up and uses certificates only
// where a distance query is cheap enough, and reaches far enough, to pay.
#include <string>
#include <vector>

namespace rsec {

enum class CertificateMode { Auto, On, Off };

struct CertificatePolicy {
  bool enabled = false;
  // One clearance query, in collision checks (measured at start-up; auto
  // turns certificates off above kAutoMaxCostRatio).
  double cost_ratio = 0;
  // An uncertified stretch of more states than this gets a clearance at its
  // middle, shorter ones are checked state by state. 0: chosen per motion
  // from the times motions take (detail::StretchCutoffTuner); fixed, the
  // counts are the same from run to run.
  int stretch_cutoff = 0;
  // Certificates use a lower bound on clearance within a factor 1 + slack of
  // it (CollisionWorld::clearanceLowerBound): at 0.5 it costs a third of the
  // exact distance on the built-ins for 70 % of its reach. 0: exact.
  double slack = 0;
  // How many segments of a motion one clearance covers (the median over
  // random motions, measured at start-up): below kAutoMinCoverage auto
  // turns certificates off, as they would certify next to nothing (a robot
  // arm's wrist links stay 2 cm apart, one segment moves a link 0.2 m).
  double coverage = 0;
};

// Times collision checks and clearance queries (at `slack`) on valid states
// of the scenario, and measures the clearances' coverage. Off: disabled
// without measuring. Auto: enabled at most kAutoMaxCostRatio and at least
// kAutoMinCoverage.
constexpr double kCertificateSlack = 0.5;
// Sc: Scenario or RobotScenario.
template <class Sc>
CertificatePolicy calibrateCertificates(const Sc& scenario, CertificateMode mode,
                                        double slack = kCertificateSlack);
constexpr double kAutoMaxCostRatio = 250;
constexpr double kAutoMinCoverage = 1;

std::string toString(CertificateMode m);
// Throws SettingsError listing the accepted names.
CertificateMode parseCertificateMode(const std::string& s);
std::vector<std::string> certificateModeNames();

}  // namespace rsec
