#include "batch/shared_roadmap.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <stop_token>
#include <thread>

#include "rsec/io/errors.h"

namespace rsec::app {

namespace fs = std::filesystem;

namespace {

using namespace std::chrono_literals;

// Touches the claim file every `period` until destroyed: its age tells the
// waiting processes that the builder is alive.
class ClaimHeartbeat {
 public:
  ClaimHeartbeat(std::string lock, std::chrono::duration<double> period)
      : thread_([lock = std::move(lock), period, this](std::stop_token stop) {
          std::unique_lock guard(mutex_);
          while (!cv_.wait_for(guard, stop, period, [&] { return stop.stop_requested(); })) {
            std::error_code ignored;
            fs::last_write_time(lock, fs::file_time_type::clock::now(), ignored);
          }
        }) {}

 private:
  std::mutex mutex_;
  std::condition_variable_any cv_;
  std::jthread thread_;  // last: stopped and joined before the mutex goes
};

bool claim(const std::string& lock) {
  const int fd = ::open(lock.c_str(), O_CREAT | O_EXCL | O_WRONLY, 0644);
  if (fd < 0) {
    if (errno == EEXIST) return false;
    throw OutputError(lock, std::strerror(errno));
  }
  ::close(fd);
  return true;
}

bool stale(const std::string& lock, double stale_seconds) {
  std::error_code ec;
  const auto touched = fs::last_write_time(lock, ec);
  if (ec) return false;  // just released: look again
  return std::chrono::duration<double>(fs::file_time_type::clock::now() - touched).count() > stale_seconds;
}

}  // namespace

bool buildOnce(const std::string& path, const std::function<void()>& build, double stale_seconds) {
  const std::string lock = path + ".lock";
  for (;;) {
    if (fs::exists(path)) return false;
    if (claim(lock)) {
      struct Release {
        const std::string& lock;
        ~Release() {
          std::error_code ignored;
          fs::remove(lock, ignored);
        }
      } release{lock};
      if (fs::exists(path)) return false;  // finished between the two looks
      const ClaimHeartbeat heartbeat(lock, std::chrono::duration<double>(stale_seconds / 6));
      build();
      return true;
    }
    // Two waiters may both take a stale claim over and both build: the same
    // deterministic roadmap, renamed into place twice. Only time is lost.
    if (stale(lock, stale_seconds)) {
      std::error_code ignored;
      fs::remove(lock, ignored);
      continue;
    }
    std::this_thread::sleep_for(200ms);
  }
}

}  // namespace rsec::app
