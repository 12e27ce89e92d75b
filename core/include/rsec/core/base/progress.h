#pragma once
// Progress of long work, reported from the serial part of an algorithm.
#include <cstddef>
#include <functional>
#include <string>

namespace rsec {

struct Progress {
  std::string stage;    // e.g. "sampling", "validating edges", "contracting"
  std::size_t done = 0;
  std::size_t total = 0;  // 0 when unknown; an estimate where the work is open-ended
  std::string detail;   // a short line of current figures
  std::string unit{};   // what done counts ("attempts", "vertices"), when not the stage's items
};

using ProgressFn = std::function<void(const Progress&)>;

}  // namespace rsec
