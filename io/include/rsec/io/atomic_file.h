#pragma once
// Output is written to a temporary file beside the target (TARGET.tmp-PID-N),
// synced to disk and renamed into place only when complete, so an
// interrupted write never leaves a file that looks valid. A temporary is
// removed when its AtomicFile is dropped uncommitted, and on SIGINT/SIGTERM
// (after SIGKILL it stays, under its .tmp- name).
#include <string>

namespace rsec {

class AtomicFile {
 public:
  // InputError when the target exists and is not a regular file, or its
  // directory does not exist.
  explicit AtomicFile(std::string target);
  ~AtomicFile();  // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& tempPath() const { return temp_; }
  void commit();  // sync, rename over the target, sync the directory; OutputError on failure

 private:
  std::string target_;
  std::string temp_;
  int slot_;  // in the signal handler's list of temporaries
  bool committed_ = false;
};

// InputError unless `target` can be written as a file: it names a file (not
// a directory), in an existing directory, and is absent or a regular file.
// Commands call it before their work, AtomicFile again before writing.
void checkOutputTarget(const std::string& target);

void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace rsec
