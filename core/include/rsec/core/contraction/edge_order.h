#pragma once
// RSEC's edge orders (the paper's "heuristics", Sec. IV-A) and contraction
// points (Sec. III-A) as policy tables: what each one is, so that the loop
// asks the policy instead of switching on the choice. A new order or point
// is one row here.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "rsec/core/graph/roadmap.h"

namespace rsec {

enum class EdgeOrder { DegSum, Fifo, Compressibility, Clearance, MotionClearance };
enum class ContractionPoint { Random, Midpoint, Endpoint };

// Whose queued edges a contraction to p re-keys, when keys follow the graph.
enum class Rekey {
  None,              // the key does not change while the edge is queued
  CommonNeighbours,  // the common neighbours of u and v change degree
  PointNeighbours,   // every neighbour of p changes neighbour set
};

// Which exact clearances an order's key reads.
enum class Clearances {
  None,
  Vertices,  // each vertex's
  Motions,   // also the least along each edge's motion
};

// What an order's key reads of an edge (u, v) when it is queued.
struct EdgeFacts {
  const RoadmapGraph& g;
  VertexId u, v;
  std::uint64_t ticket;               // the push's sequence number
  std::span<const double> clearance;  // per vertex; empty unless the order needs clearances
  double motion_clearance = 0;        // the least clearance along the motion; Clearances::Motions only
};

struct EdgeOrderPolicy {
  EdgeOrder order;
  const char* name;  // on the command line and in files
  const char* help;
  double (*key)(const EdgeFacts& edge);  // lower is contracted first
  Rekey rekey;
  Clearances clearances;
  bool needsClearances() const { return clearances != Clearances::None; }
};

struct ContractionPointPolicy {
  ContractionPoint point;
  const char* name;
  const char* help;
  bool random;    // drawn anew at each try: a retry may find a better point
  bool endpoint;  // p is the busier end's own state, whose edges need no check
  // The fractions of the way from u to v where p may lie, as ranges [lo, hi]
  // (the drift pre-tests rule out an edge none of whose points can pass).
  std::array<std::array<double, 2>, 2> ranges;
  std::size_t range_count;
  std::span<const std::array<double, 2>> fractions() const { return {ranges.data(), range_count}; }
};

const EdgeOrderPolicy& policyOf(EdgeOrder order);
const ContractionPointPolicy& policyOf(ContractionPoint point);

std::string toString(EdgeOrder order);
std::string toString(ContractionPoint point);
// SettingsError listing the accepted names.
EdgeOrder parseEdgeOrder(const std::string& name);
ContractionPoint parseContractionPoint(const std::string& name);
std::vector<std::string> edgeOrderNames();
std::vector<std::string> contractionPointNames();
// "name (help), ..." for a help text.
std::string edgeOrderChoices();
std::string contractionPointChoices();

}  // namespace rsec
