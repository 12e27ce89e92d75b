#include "atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>

#include "input_error.h"

namespace rsec {

namespace {
std::atomic<unsigned> counter{0};
}

AtomicFile::AtomicFile(std::string target)
    : target_(std::move(target)),
      temp_(target_ + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++)) {}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void AtomicFile::commit() {
  std::error_code ec;
  std::filesystem::rename(temp_, target_, ec);
  if (ec) throw InputError(target_, "", "cannot write: " + ec.message());
  committed_ = true;
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  AtomicFile file(path);
  {
    std::ofstream out(file.tempPath(), std::ios::binary);
    out << content;
    out.flush();
    if (!out) throw InputError(path, "", "cannot write");
  }
  file.commit();
}

}  // namespace rsec
