// A simulation task as a child process: posix_spawn of the graintwin executable with its
// output into OUTPUT.log, polled so that a stop request can end it.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "graintwin/calibrate/run_executor.h"
#include "graintwin/core/error.h"

extern char** environ;

namespace graintwin::calibrate {

namespace {

namespace fs = std::filesystem;

std::string lastLines(const std::string& path, size_t lines) {
  std::ifstream in(path);
  std::vector<std::string> all;
  for (std::string l; std::getline(in, l);) all.push_back(l);
  std::string out;
  for (size_t k = all.size() > lines ? all.size() - lines : 0; k < all.size(); ++k)
    out += all[k] + "\n";
  return out;
}

pid_t spawn(const std::string& program, const SimulationTask& task, const std::string& log) {
  std::vector<std::string> argv_text{program};
  argv_text.insert(argv_text.end(), task.arguments.begin(), task.arguments.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw Error("cannot start " + program + ": " + std::strerror(rc), GT_CODE_LOCATION);
  return pid;
}

int exitCodeOf(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

}  // namespace

std::string selfExecutable() { return fs::read_symlink("/proc/self/exe").string(); }

TaskOutcome runTaskProcess(const std::string& program, const SimulationTask& task,
                           const std::function<bool()>& stop) {
  std::error_code ec;
  fs::remove_all(task.output, ec);  // a killed earlier attempt's partial folder
  fs::create_directories(fs::path(task.output).parent_path(), ec);
  TaskOutcome out;
  out.log_path = task.output + ".log";
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = spawn(program, task, out.log_path);
  bool signalled = false;
  int status = 0;
  while (true) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) throw Error("waitpid failed for " + program, GT_CODE_LOCATION);
    if (!signalled && stop && stop()) {
      ::kill(pid, SIGTERM);
      signalled = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  out.exit_code = exitCodeOf(status);
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.log_tail = lastLines(out.log_path, 8);
  return out;
}

}  // namespace graintwin::calibrate
