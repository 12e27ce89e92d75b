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
    stage_starts_.try_emplace(p.stage, now);
  } else if (now - last_ < (tty_ ? std::chrono::milliseconds(500) : std::chrono::milliseconds(10000)) &&
             p.done != p.total) {
    return;
  }
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - stage_starts_.at(p.stage)).count();
  std::string line = p.stage + ": " + std::to_string(p.done);
  if (p.total) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "/%zu (%zu%%)", p.total, 100 * p.done / p.total);
    line += buf;
    if (p.done > 0 && p.done < p.total) {
      line += ", ETA ";
      line += formatSeconds(elapsed * static_cast<double>(p.total - p.done) / static_cast<double>(p.done));
    }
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
