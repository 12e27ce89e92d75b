#pragma once
// Runs the `rsec` binary (RSEC_BINARY, set by the apps tests' CMake) and
// collects its exit code and output.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>

namespace rsec::test {

struct CommandResult {
  int code;
  std::string output;  // stdout and stderr
  long peak_rss_kb = 0;  // of the command and what it ran (runRsecMeasured only)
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

// As runRsec, with the peak resident set size of the process (wait4's rusage).
inline CommandResult runRsecMeasured(const std::string& args) {
  char out_path[] = "/tmp/rsec-command-XXXXXX";
  const int out = mkstemp(out_path);
  const std::string cmd = "exec " + std::string(RSEC_BINARY) + " " + args;
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(out, 1), dup2(out, 2);
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  std::string text;
  std::array<char, 4096> buf{};
  for (ssize_t n; (n = pread(out, buf.data(), buf.size(), static_cast<off_t>(text.size()))) > 0;) text.append(buf.data(), n);
  close(out);
  unlink(out_path);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text, usage.ru_maxrss};
}

}  // namespace rsec::test
