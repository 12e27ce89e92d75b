#include "rsec_settings.h"

#include <cmath>
#include <stdexcept>

#include "enum_names.h"

namespace rsec {

namespace {

constexpr NameTable<ContractionPoint, 3> kPoints{
    {{ContractionPoint::Random, "random"}, {ContractionPoint::Midpoint, "midpoint"}, {ContractionPoint::Endpoint, "endpoint"}}};
constexpr NameTable<EdgeOrder, 4> kOrders{{{EdgeOrder::DegSum, "deg_sum"},
                                                                     {EdgeOrder::Fifo, "fifo"},
                                                                     {EdgeOrder::Compressibility, "compressibility"},
                                                                     {EdgeOrder::Clearance, "clearance"}}};

}  // namespace

void RsecSettings::validate() const {
  if (!(drift > 0.0) || !std::isfinite(drift)) throw std::invalid_argument("drift: must be a positive number");
  if (target_compression && !(*target_compression >= 1.0))
    throw std::invalid_argument("target_compression: must be at least 1");
  if (max_seconds && !(*max_seconds > 0.0)) throw std::invalid_argument("max_seconds: must be positive");
  if (window && *window == 0) throw std::invalid_argument("window: must be at least 1");
}

std::string toString(ContractionPoint p) { return nameOf(kPoints, p); }
std::string toString(EdgeOrder h) { return nameOf(kOrders, h); }
ContractionPoint parseContractionPoint(const std::string& s) { return parseName(kPoints, s, "point"); }
EdgeOrder parseEdgeOrder(const std::string& s) { return parseName(kOrders, s, "heuristic"); }

}  // namespace rsec
