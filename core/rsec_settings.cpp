#include "rsec_settings.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace rsec {

namespace {

constexpr std::array<std::pair<ContractionPoint, const char*>, 3> kPoints{
    {{ContractionPoint::Random, "random"}, {ContractionPoint::Midpoint, "midpoint"}, {ContractionPoint::Endpoint, "endpoint"}}};
constexpr std::array<std::pair<EdgeOrder, const char*>, 4> kOrders{{{EdgeOrder::DegSum, "deg_sum"},
                                                                     {EdgeOrder::Fifo, "fifo"},
                                                                     {EdgeOrder::Compressibility, "compressibility"},
                                                                     {EdgeOrder::Clearance, "clearance"}}};

template <typename E, std::size_t N>
std::string nameOf(const std::array<std::pair<E, const char*>, N>& table, E value) {
  for (const auto& [v, name] : table)
    if (v == value) return name;
  return "?";
}

template <typename E, std::size_t N>
E parse(const std::array<std::pair<E, const char*>, N>& table, const std::string& s, const char* field) {
  std::string names;
  for (const auto& [v, name] : table) {
    if (s == name) return v;
    names += names.empty() ? name : std::string(", ") + name;
  }
  throw std::invalid_argument(std::string(field) + ": unknown '" + s + "' (one of " + names + ")");
}

}  // namespace

void RsecSettings::validate() const {
  if (!(drift > 0.0) || !std::isfinite(drift)) throw std::invalid_argument("drift: must be a positive number");
  if (target_compression && !(*target_compression >= 1.0))
    throw std::invalid_argument("target_compression: must be at least 1");
  if (max_seconds && !(*max_seconds > 0.0)) throw std::invalid_argument("max_seconds: must be positive");
}

std::string toString(ContractionPoint p) { return nameOf(kPoints, p); }
std::string toString(EdgeOrder h) { return nameOf(kOrders, h); }
ContractionPoint parseContractionPoint(const std::string& s) { return parse(kPoints, s, "point"); }
EdgeOrder parseEdgeOrder(const std::string& s) { return parse(kOrders, s, "heuristic"); }

}  // namespace rsec
