#pragma once
// What the commands print: throttled progress with an ETA on stderr, and
// summary lines on stdout.
#include <chrono>
#include <map>
#include <string>

#include "rsec/core/base/progress.h"

namespace rsec::app {

class ProgressPrinter {
 public:
  explicit ProgressPrinter(bool quiet = false);
  ~ProgressPrinter() { finish(); }
  void operator()(const Progress& p);
  ProgressFn fn() {
    return [this](const Progress& p) { (*this)(p); };
  }
  void finish();  // ends the progress line

 private:
  using Clock = std::chrono::steady_clock;
  bool quiet_;
  // On a terminal the line is redrawn in place twice a second; in a log, a
  // new line at most every 10 s keeps long runs readable.
  bool tty_;
  bool open_ = false;
  std::string stage_;
  // When each stage was first reported: the batch interleaves its job count
  // with each job's own stages, and an ETA needs the job count's real start.
  struct Start {
    Clock::time_point time;
    std::size_t done;
  };
  std::map<std::string, Start> stage_starts_;
  Clock::time_point last_ = Clock::time_point{};
};

std::string formatSeconds(double s);

}  // namespace rsec::app
