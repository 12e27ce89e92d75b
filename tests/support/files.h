#pragma once
// Files for the tests of the layers that read and write them: temporary
// directories, whole-file reads, and the message of an InputError.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "rsec/io/errors.h"

namespace rsec::test {

// The message of the InputError that f throws, or "no error".
template <typename F>
std::string inputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// A file's whole content.
inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// A fresh directory under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir() : path_(std::filesystem::temp_directory_path() / ("rsec-test-" + std::to_string(testing_counter()++))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  void write(const std::string& name, const std::string& content) const { std::ofstream(file(name)) << content; }

 private:
  static int& testing_counter() {
    static int n = static_cast<int>(::getpid()) * 1000;
    return n;
  }
  std::filesystem::path path_;
};

}  // namespace rsec::test
