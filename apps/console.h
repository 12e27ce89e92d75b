#pragma once
// What the commands print: throttled progress with an ETA on stderr, and
// summary lines on stdout.
#include <chrono>
#include <string>

#include "progress.h"

namespace rsec::app {

class ProgressPrinter {
 public:
  explicit ProgressPrinter(bool quiet = false) : quiet_(quiet) {}
  ~ProgressPrinter() { finish(); }
  void operator()(const Progress& p);
  ProgressFn fn() {
    return [this](const Progress& p) { (*this)(p); };
  }
  void finish();  // ends the progress line

 private:
  using Clock = std::chrono::steady_clock;
  bool quiet_;
  bool open_ = false;
  std::string stage_;
  Clock::time_point stage_start_ = Clock::now();
  Clock::time_point last_ = Clock::time_point{};
};

std::string formatSeconds(double s);

}  // namespace rsec::app
