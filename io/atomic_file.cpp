#include "rsec/io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>

#include "rsec/io/errors.h"

namespace rsec {

namespace fs = std::filesystem;

namespace {

std::atomic<unsigned> counter{0};

// The live temporaries, for the signal handler: fixed storage, because a
// handler may only call async-signal-safe functions (unlink, signal, raise).
constexpr int kSlots = 64;
constexpr std::size_t kMaxPath = 4096;
std::array<std::array<char, kMaxPath>, kSlots> temp_paths{};
std::array<std::atomic<bool>, kSlots> claimed{};  // taken by an AtomicFile
std::array<std::atomic<bool>, kSlots> ready{};    // its path is complete

extern "C" void removeTemporaries(int sig) {
  for (int i = 0; i < kSlots; ++i)
    if (ready[i].load()) ::unlink(temp_paths[i].data());
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void installHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : {SIGINT, SIGTERM}) {
      const auto previous = std::signal(sig, removeTemporaries);
      if (previous != SIG_DFL) std::signal(sig, previous);  // keep a handler the program set itself
    }
  });
}

int claimSlot(const std::string& path) {
  if (path.size() >= kMaxPath) return -1;
  for (int i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (claimed[i].compare_exchange_strong(expected, true)) {
      std::memcpy(temp_paths[i].data(), path.c_str(), path.size() + 1);
      ready[i].store(true);
      return i;
    }
  }
  return -1;  // more than kSlots at once: still removed by the destructor
}

void releaseSlot(int slot) {
  if (slot < 0) return;
  ready[slot].store(false);
  claimed[slot].store(false);
}

void syncPath(const std::string& path, int flags, const std::string& target) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  const bool ok = fd >= 0 && ::fsync(fd) == 0;
  const int err = errno;
  if (fd >= 0) ::close(fd);
  if (!ok) throw OutputError(target, std::strerror(err));
}

}  // namespace

void checkOutputTarget(const std::string& target) {
  const fs::path p(target);
  if (target.empty() || target.back() == '/' || !p.has_filename())
    throw InputError(target, "", "an output must be a file name, not a directory");
  std::error_code ec;
  const auto status = fs::status(p, ec);
  if (fs::exists(status) && !fs::is_regular_file(status))
    throw InputError(target, "", "exists and is not a regular file: refusing to replace it");
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  if (!fs::is_directory(dir, ec)) throw InputError(target, "", "directory " + dir.string() + " does not exist");
}


AtomicFile::AtomicFile(std::string target) : target_(std::move(target)) {
  checkOutputTarget(target_);
  temp_ = target_ + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  installHandlers();
  slot_ = claimSlot(temp_);
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
  releaseSlot(slot_);
}

void AtomicFile::commit() {
  syncPath(temp_, O_RDONLY, target_);
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  if (ec) throw OutputError(target_, ec.message());
  committed_ = true;
  const fs::path dir = fs::path(target_).parent_path();
  syncPath(dir.empty() ? "." : dir.string(), O_RDONLY | O_DIRECTORY, target_);
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  AtomicFile file(path);
  {
    std::ofstream out(file.tempPath(), std::ios::binary);
    if (!out) throw OutputError(path, "cannot create " + file.tempPath());
    out << content;
    out.flush();
    if (!out) throw OutputError(path, "write failed (disk full?)");
  }
  file.commit();
}

}  // namespace rsec
