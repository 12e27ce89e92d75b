#pragma once
// Every parameter of RSEC in one place, with its default and its check
// (paper, Sections II and III). The CLI fills it; the output file records it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rsec/core/world/certificates.h"
#include "rsec/core/contraction/edge_order.h"

namespace rsec {

// When an edge whose contraction failed is tried again (detail/edge_queue.h):
//  - paper: whenever a contraction changes an end's neighbours (paper, Sec. III);
//  - changed: when what refused it changed (the neighbour whose motion was
//    blocked is contracted away), and besides that for at most `redraws`
//    retries with a new random point;
//  - off: never.
enum class Reinsertion { Paper, Changed, Off };

struct RsecSettings {
  double drift = 0.04;  // drift bound, as a share of the workspace bounding-box diagonal (the paper's middle column)
  ContractionPoint point = ContractionPoint::Random;
  EdgeOrder order = EdgeOrder::DegSum;  // the paper's "heuristic", as files and the command line call it
  Reinsertion reinsert = Reinsertion::Paper;
  unsigned redraws = 2;  // changed: retries with a new point while the refusal's cause stands (random points only)
  std::uint64_t seed = 1;
  CertificateMode certificates = CertificateMode::Auto;  // safety certificates: the same answers, fewer checks
  // Attempts evaluated ahead of the commit (default: 8 per thread; 1 serially).
  // Any size gives the same roadmap.
  std::optional<std::size_t> window;
  // Beyond the paper, both off by default.
  // Relaxed contraction: up to `relax` neighbours of u and v may be left
  // unjoined to p, when each still reaches p within relax_stretch times its
  // old distance to u or v.
  std::size_t relax = 0;
  double relax_stretch = 1.5;
  // Stretch guard: after a contraction, every two of p's neighbours a and b
  // are joined by a path of at most max_stretch·|ab|, or of at most what they
  // had before when that was longer already. The straight-line distance is
  // the reference because it does not move: a bound against the previous
  // graph would compound from one contraction to the next.
  std::optional<double> max_stretch;
  std::optional<double> target_compression;  // stop once size(original)/size(current) reaches it
  std::optional<double> max_seconds;         // stop after this much time

  // Throws SettingsError naming the field.
  void validate() const;
};

// The relaxed contraction as a method of its own: RSEC that leaves up to
// `relax` (at least 1; 2 by default) blocked neighbours unjoined.
struct RelaxedSettings : RsecSettings {
  RelaxedSettings() { relax = 2; }
  void validate() const;
};

std::string toString(Reinsertion r);
Reinsertion parseReinsertion(const std::string& s);  // SettingsError listing the accepted names
std::vector<std::string> reinsertionNames();

}  // namespace rsec
