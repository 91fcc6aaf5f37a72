// Running the graintwin binary from a test (targets that define GRAINTWIN_BINARY).
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace graintwin::test {

// Runs the binary with `args` (stdout and stderr to `log`) and returns its exit code, or -1
// when it did not exit normally.
inline int runGraintwin(const std::string& args, const std::string& log) {
  const std::string command =
      std::string("'") + GRAINTWIN_BINARY + "' " + args + " > '" + log + "' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Starts the binary with `args` (after the program name) in a child process, stderr to `log` and
// stdout to /dev/null, and returns the child's pid (-1: fork failed); the caller waits for it.
// A child that cannot run the binary exits 127.
inline pid_t startGraintwin(const std::vector<std::string>& args, const std::string& log) {
  std::vector<std::string> strings = {GRAINTWIN_BINARY};
  strings.insert(strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : strings) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid != 0) return pid;
  freopen(log.c_str(), "w", stderr);
  freopen("/dev/null", "w", stdout);
  execv(GRAINTWIN_BINARY, argv.data());
  _exit(127);
}

// Polls `condition` every few milliseconds until it holds (true) or `seconds` have passed
// (false).
inline bool waitFor(const std::function<bool()>& condition, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!condition()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace graintwin::test
