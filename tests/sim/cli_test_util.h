// Running the graintwin binary from a test (targets that define GRAINTWIN_BINARY).
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <string>

namespace graintwin::test {

// Runs the binary with `args` (stdout and stderr to `log`) and returns its exit code, or -1
// when it did not exit normally.
inline int runGraintwin(const std::string& args, const std::string& log) {
  const std::string command =
      std::string("'") + GRAINTWIN_BINARY + "' " + args + " > '" + log + "' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace graintwin::test
