#pragma once
// Progress of long work, reported from the serial part of an algorithm.
#include <cstddef>
#include <functional>
#include <string>

namespace rsec {

struct Progress {
  std::string stage;    // e.g. "sampling", "validating edges", "contracting"
  std::size_t done = 0;
  std::size_t total = 0;  // 0 when unknown
  std::string detail;   // a short line of current figures
};

using ProgressFn = std::function<void(const Progress&)>;

}  // namespace rsec
