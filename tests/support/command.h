#pragma once
// Runs the `rsec` binary (RSEC_BINARY, set by the apps tests' CMake) and
// collects its exit code and output.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>

namespace rsec::test {

struct CommandResult {
  int code;
  std::string output;  // stdout and stderr
};

inline CommandResult runRsec(const std::string& args) {
  const std::string cmd = std::string(RSEC_BINARY) + " " + args + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe.get())) out += buf.data();
  const int status = pclose(pipe.release());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace rsec::test
