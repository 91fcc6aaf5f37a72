// A simulation task as a child process: fork and exec of the graintwin executable with its
// output into OUTPUT.log, polled so that a stop request can end it.
#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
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

// fork + exec rather than posix_spawn: the child asks the kernel to kill it when the thread
// that started it dies (PR_SET_PDEATHSIG), so a campaign killed with SIGKILL leaves no twin
// running on into the folder its resume runs again. Only async-signal-safe calls after fork.
pid_t spawn(const std::string& program, const SimulationTask& task, const std::string& log) {
  std::vector<std::string> argv_text{program};
  argv_text.insert(argv_text.end(), task.arguments.begin(), task.arguments.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (out < 0) throw Error("cannot write " + log + ": " + std::strerror(errno), GT_CODE_LOCATION);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the parent died before the request
    const int in = ::open("/dev/null", O_RDONLY);
    if (in < 0 || ::dup2(in, STDIN_FILENO) < 0 || ::dup2(out, STDOUT_FILENO) < 0 ||
        ::dup2(out, STDERR_FILENO) < 0)
      ::_exit(127);
    ::close(in);
    ::execve(program.c_str(), argv.data(), environ);
    ::_exit(127);
  }
  ::close(out);
  if (pid < 0) throw Error("cannot start " + program + ": " + std::strerror(errno), GT_CODE_LOCATION);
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
  out.stopped = signalled;
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.log_tail = lastLines(out.log_path, 8);
  return out;
}

}  // namespace graintwin::calibrate
