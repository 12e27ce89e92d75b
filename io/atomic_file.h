#pragma once
// Output is written to a temporary file beside the target and renamed into
// place only when complete, so an interrupted write never leaves a file
// that looks valid.
#include <string>

namespace rsec {

class AtomicFile {
 public:
  explicit AtomicFile(std::string target);
  ~AtomicFile();  // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& tempPath() const { return temp_; }
  void commit();  // rename over the target

 private:
  std::string target_;
  std::string temp_;
  bool committed_ = false;
};

void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace rsec
