#pragma once
// When safety certificates are used (see local_planner.h). A clearance query
// costs many collision checks (8-100x on the built-in meshes, measured in
// shared notes), so `auto` measures both costs on the scenario at start-up
// and uses certificates only where a distance query is cheap enough to pay.
#include <string>
#include <vector>

namespace rsec {

struct Scenario;

enum class CertificateMode { Auto, On, Off };

struct CertificatePolicy {
  bool enabled = false;
  double cost_ratio = 0;  // one clearance query, in collision checks (measured)
  // An uncertified stretch of more states than this gets a clearance at its
  // middle; shorter ones are checked state by state.
  int stretch_cutoff = 0;
};

// Times collision checks and clearance queries on valid states of the
// scenario. Off: disabled without measuring. Auto: enabled below kAutoMaxCostRatio.
CertificatePolicy calibrateCertificates(const Scenario& scenario, CertificateMode mode);
constexpr double kAutoMaxCostRatio = 250;

std::string toString(CertificateMode m);
// Throws std::invalid_argument listing the accepted names.
CertificateMode parseCertificateMode(const std::string& s);
std::vector<std::string> certificateModeNames();

}  // namespace rsec
