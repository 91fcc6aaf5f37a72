#include "graintwin/calibrate/mpi_executor.h"

#include <chrono>
#include <deque>
#include <map>
#include <thread>

#include <nlohmann/json.hpp>

#include "graintwin/core/error.h"

#ifdef GRAINTWIN_HAVE_MPI
// The C API only (Open MPI and MPICH otherwise pull in their removed C++ bindings).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace graintwin::calibrate {

#ifdef GRAINTWIN_HAVE_MPI

namespace {

using nlohmann::json;

constexpr int kTagTask = 1;
constexpr int kTagOutcome = 2;
constexpr int kTagStop = 3;

void sendText(const std::string& text, int to, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

std::string receiveText(const MPI_Status& probed) {
  int count = 0;
  MPI_Get_count(&probed, MPI_CHAR, &count);
  std::string text(static_cast<size_t>(count), '\0');
  MPI_Recv(text.data(), count, MPI_CHAR, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return text;
}

json taskJson(const SimulationTask& t) {
  return {{"run", t.run}, {"recording", t.recording}, {"output", t.output}, {"arguments", t.arguments}};
}

SimulationTask taskFrom(const json& j) {
  SimulationTask t;
  t.run = j.at("run").get<int>();
  t.recording = j.at("recording").get<size_t>();
  t.output = j.at("output").get<std::string>();
  t.arguments = j.at("arguments").get<std::vector<std::string>>();
  return t;
}

class MpiExecutor : public RunExecutor {
 public:
  MpiExecutor(int size, std::string program) : size_(size), program_(std::move(program)) {
    if (size_ < 2)
      throw Error("--mpi needs at least 2 ranks (rank 0 proposes, the others simulate)",
                  GT_CODE_LOCATION);
  }
  ~MpiExecutor() override {
    for (int r = 1; r < size_; ++r) sendText("", r, kTagStop);
  }

  void run(const std::vector<SimulationTask>& tasks, const TaskDone& done,
           const std::function<bool()>& stop) override {
    std::deque<int> idle;
    for (int r = 1; r < size_; ++r) idle.push_back(r);
    std::map<int, size_t> busy;  // rank -> task
    size_t next = 0;
    while (next < tasks.size() || !busy.empty()) {
      const bool stopping = stop && stop();
      while (!stopping && next < tasks.size() && !idle.empty()) {
        const int rank = idle.front();
        idle.pop_front();
        sendText(taskJson(tasks[next]).dump(), rank, kTagTask);
        busy[rank] = next++;
      }
      if (stopping && busy.empty()) return;
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, kTagOutcome, MPI_COMM_WORLD, &flag, &status);
      if (!flag) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        continue;
      }
      const json o = json::parse(receiveText(status));
      TaskOutcome outcome;
      outcome.exit_code = o.at("exit_code").get<int>();
      outcome.wall_time = o.at("wall_time_s").get<double>();
      outcome.log_path = o.at("log_path").get<std::string>();
      outcome.log_tail = o.at("log_tail").get<std::string>();
      const size_t k = busy.at(status.MPI_SOURCE);
      busy.erase(status.MPI_SOURCE);
      idle.push_back(status.MPI_SOURCE);
      if (!(stop && stop() && outcome.exit_code != 0)) done(tasks[k], outcome);
    }
  }

  int slots() const override { return size_ - 1; }

 private:
  int size_;
  std::string program_;
};

}  // namespace

bool mpiAvailable() { return true; }

int mpiStart(int& size) {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return rank;
}

void mpiFinish() { MPI_Finalize(); }

std::unique_ptr<RunExecutor> makeMpiExecutor(int size, std::string program) {
  return std::make_unique<MpiExecutor>(size, std::move(program));
}

void runMpiWorker(const std::string& program) {
  while (true) {
    MPI_Status status;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    const std::string text = receiveText(status);
    if (status.MPI_TAG == kTagStop) return;
    const TaskOutcome o = runTaskProcess(program, taskFrom(json::parse(text)), {});
    const json reply = {{"exit_code", o.exit_code},
                        {"wall_time_s", o.wall_time},
                        {"log_path", o.log_path},
                        {"log_tail", o.log_tail}};
    sendText(reply.dump(), 0, kTagOutcome);
  }
}

#else

namespace {
[[noreturn]] void noMpi() {
  throw Error("this graintwin was built without MPI (install libopenmpi-dev and build again)",
              GT_CODE_LOCATION);
}
}  // namespace

bool mpiAvailable() { return false; }
int mpiStart(int&) { noMpi(); }
void mpiFinish() {}
std::unique_ptr<RunExecutor> makeMpiExecutor(int, std::string) { noMpi(); }
void runMpiWorker(const std::string&) { noMpi(); }

#endif

}  // namespace graintwin::calibrate
