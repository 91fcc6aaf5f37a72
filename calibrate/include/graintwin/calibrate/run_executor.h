// Executors run what the campaign gives them and nothing else (architecture.md, "Campaigns"):
// one simulation task is one `graintwin twin` of one recording with one parameter set, in its
// own folder, as a child process that dies with the campaign (a killed campaign leaves no
// half-run state in itself; a killed child leaves a folder without metrics.json, which a resume runs again). The local
// executor keeps `jobs` children at once; the MPI executor (mpi_executor.h) hands the tasks to
// the other ranks, which run them the same way. The outcome of a task does not depend on where
// or beside what it ran (the engine is thread-count independent), so --jobs, MPI and resume
// give the same campaign.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace graintwin::calibrate {

struct SimulationTask {
  int run = 0;                         // campaign run id
  size_t recording = 0;                // index into the spec's recordings
  std::string output;                  // the twin's REPORT_DIR (removed first if present)
  std::vector<std::string> arguments;  // after `graintwin`, e.g. {"twin", REC, "--set", ...}
};

struct TaskOutcome {
  int exit_code = -1;     // the child's exit code; 128 + signal when killed by one
  double wall_time = 0;   // s
  std::string log_path;   // the child's stdout and stderr
  std::string log_tail;   // its last lines (for a failed task's message)
  bool stopped = false;   // ended by a stop request (SIGTERM sent): no result, run it again
};

using TaskDone = std::function<void(const SimulationTask&, const TaskOutcome&)>;

class RunExecutor {
 public:
  virtual ~RunExecutor() = default;
  // Runs every task; calls `done` (in the calling thread) as each ends, in completion order.
  // Returns early, with the unfinished tasks' children ended, when `stop()` turns true.
  virtual void run(const std::vector<SimulationTask>& tasks, const TaskDone& done,
                   const std::function<bool()>& stop) = 0;
  // How many tasks run at once.
  virtual int slots() const = 0;
};

// `jobs` children of `program` (the graintwin executable) at once.
std::unique_ptr<RunExecutor> makeLocalExecutor(int jobs, std::string program);

// Runs one task to its end as a child process (the local executor and each MPI worker).
// `stop` is polled; when it turns true the child gets SIGTERM and the outcome is "stopped".
TaskOutcome runTaskProcess(const std::string& program, const SimulationTask& task,
                           const std::function<bool()>& stop);

// The running graintwin executable (/proc/self/exe).
std::string selfExecutable();

}  // namespace graintwin::calibrate
