#include "common/console.h"

#include <unistd.h>

#include <cstdio>

namespace rsec::app {

std::string formatSeconds(double s) {
  char buf[32];
  if (s < 120) std::snprintf(buf, sizeof buf, "%.1f s", s);
  else if (s < 7200) std::snprintf(buf, sizeof buf, "%.1f min", s / 60);
  else std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  return buf;
}

ProgressPrinter::ProgressPrinter(bool quiet) : quiet_(quiet), tty_(::isatty(STDERR_FILENO) != 0) {}

void ProgressPrinter::operator()(const Progress& p) {
  if (quiet_) return;
  const auto now = Clock::now();
  if (p.stage != stage_) {
    finish();
    stage_ = p.stage;
    stage_starts_.try_emplace(p.stage, Start{now, p.done});
  } else if (now - last_ < (tty_ ? std::chrono::milliseconds(500) : std::chrono::milliseconds(10000)) &&
             p.done != p.total) {
    return;
  }
  last_ = now;
  // The rate since the stage's first report: the first report comes after
  // its first piece of work, whose time it cannot know.
  const Start& start = stage_starts_.at(p.stage);
  const double elapsed = std::chrono::duration<double>(now - start.time).count();
  std::string line = p.stage + ": " + std::to_string(p.done);
  if (p.total) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "/%zu (%zu%%)", p.total, 100 * p.done / p.total);
    line += buf;
  }
  if (!p.unit.empty()) line += " " + p.unit;
  if (p.total && p.done < p.total) {
    line += ", ETA ";
    line += p.done > start.done && elapsed > 0.5
                ? formatSeconds(elapsed * static_cast<double>(p.total - p.done) / static_cast<double>(p.done - start.done))
                : std::string("...");
  }
  if (!p.detail.empty()) line += ", " + p.detail;
  std::fprintf(stderr, tty_ ? "\r\033[K%s" : "%s\n", line.c_str());
  std::fflush(stderr);
  open_ = tty_;
}

void ProgressPrinter::finish() {
  if (open_) std::fputc('\n', stderr);
  open_ = false;
}

}  // namespace rsec::app
