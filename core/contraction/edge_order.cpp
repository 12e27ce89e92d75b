#include "rsec/core/contraction/edge_order.h"

#include <algorithm>

#include "rsec/core/base/settings_error.h"

namespace rsec {

namespace {

double degreeSum(const EdgeFacts& e) { return static_cast<double>(e.g.degree(e.u) + e.g.degree(e.v)); }

double pushOrder(const EdgeFacts& e) { return static_cast<double>(e.ticket); }

// |N(u) ∩ N(v)| / |N(u) ∪ N(v)|, high first.
double compressibility(const EdgeFacts& e) {
  const double common = static_cast<double>(e.g.commonNeighborCount(e.u, e.v));
  return -common / (static_cast<double>(e.g.degree(e.u) + e.g.degree(e.v)) - common);
}

// The smaller of the ends' clearances, high first.
double endClearance(const EdgeFacts& e) { return -std::min(e.clearance[e.u], e.clearance[e.v]); }

// The paper's "distance of the edge from the closest obstacle": the least
// clearance along its motion, high first.
double motionClearance(const EdgeFacts& e) { return -e.motion_clearance; }

constexpr std::array<EdgeOrderPolicy, 5> kOrders{{
    {EdgeOrder::DegSum, "deg_sum", "low degree sum first", degreeSum, Rekey::CommonNeighbours, Clearances::None},
    {EdgeOrder::Fifo, "fifo", "first queued first", pushOrder, Rekey::None, Clearances::None},
    {EdgeOrder::Compressibility, "compressibility", "|N∩N|/|N∪N|, high first", compressibility,
     Rekey::PointNeighbours, Clearances::None},
    {EdgeOrder::Clearance, "clearance", "the smaller of the ends' clearances, high first", endClearance, Rekey::None,
     Clearances::Vertices},
    {EdgeOrder::MotionClearance, "motion_clearance",
     "the least clearance along the edge's motion, the paper's definition, high first", motionClearance, Rekey::None,
     Clearances::Motions},
}};

constexpr std::array<ContractionPointPolicy, 3> kPoints{{
    {ContractionPoint::Random, "random", "along the edge, drawn anew at each try", true, false, {{{0.0, 1.0}}}, 1},
    {ContractionPoint::Midpoint, "midpoint", "the middle of the edge", false, false, {{{0.5, 0.5}}}, 1},
    {ContractionPoint::Endpoint, "endpoint", "the busier end: fewer checks", false, true, {{{0.0, 0.0}, {1.0, 1.0}}}, 2},
}};

template <typename Table>
auto parse(const Table& table, const std::string& name, const char* field) {
  std::string names;
  for (const auto& row : table) {
    if (name == row.name) return row;
    names += (names.empty() ? "" : ", ") + std::string(row.name);
  }
  throw SettingsError(std::string(field) + ": unknown '" + name + "' (one of " + names + ")");
}

template <typename Table>
std::vector<std::string> namesOf(const Table& table) {
  std::vector<std::string> out;
  for (const auto& row : table) out.push_back(row.name);
  return out;
}

template <typename Table>
std::string choicesOf(const Table& table) {
  std::string out;
  for (const auto& row : table) out += (out.empty() ? "" : ", ") + std::string(row.name) + " (" + row.help + ")";
  return out;
}

}  // namespace

const EdgeOrderPolicy& policyOf(EdgeOrder order) {
  return *std::ranges::find_if(kOrders, [&](const auto& row) { return row.order == order; });
}
const ContractionPointPolicy& policyOf(ContractionPoint point) {
  return *std::ranges::find_if(kPoints, [&](const auto& row) { return row.point == point; });
}

std::string toString(EdgeOrder order) { return policyOf(order).name; }
std::string toString(ContractionPoint point) { return policyOf(point).name; }
EdgeOrder parseEdgeOrder(const std::string& name) { return parse(kOrders, name, "heuristic").order; }
ContractionPoint parseContractionPoint(const std::string& name) { return parse(kPoints, name, "point").point; }
std::vector<std::string> edgeOrderNames() { return namesOf(kOrders); }
std::vector<std::string> contractionPointNames() { return namesOf(kPoints); }
std::string edgeOrderChoices() { return choicesOf(kOrders); }
std::string contractionPointChoices() { return choicesOf(kPoints); }

}  // namespace rsec
