// Runs the built `biped` command as a user would, for the command-line tests: its exit code and
// everything it printed (stdout and stderr together).
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace biped::test_support {

struct CommandResult {
  int code = -1;       ///< exit code; -1 when it did not exit normally
  std::string output;  ///< stdout and stderr
};

/// `build/app/biped ARGS` (ARGS as shell words), from the current directory.
inline CommandResult run_biped(const std::string& args) {
  const std::string cmd = std::string(BIPED_BINARY_DIR) + "/app/biped " + args + " 2>&1";
  CommandResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), static_cast<int>(buf.size()), p) != nullptr) r.output += buf.data();
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace biped::test_support
