// The local executor: up to `jobs` tasks at once, each a child process watched by its own
// thread (the threads only wait; the children compute).
#include <atomic>
#include <condition_variable>
#include <exception>
#include <deque>
#include <mutex>
#include <thread>

#include "graintwin/calibrate/run_executor.h"
#include "graintwin/core/error.h"

namespace graintwin::calibrate {

namespace {

class LocalExecutor : public RunExecutor {
 public:
  LocalExecutor(int jobs, std::string program) : jobs_(jobs), program_(std::move(program)) {
    GT_ASSERT(jobs_ >= 1);
  }

  void run(const std::vector<SimulationTask>& tasks, const TaskDone& done,
           const std::function<bool()>& stop) override {
    std::mutex m;
    std::condition_variable cv;
    std::deque<size_t> next;
    for (size_t k = 0; k < tasks.size(); ++k) next.push_back(k);
    std::deque<std::pair<size_t, TaskOutcome>> finished;
    size_t running = 0;
    std::vector<std::thread> threads;
    // An exception (a child that cannot start, a store that cannot be written) ends the other
    // children like a stop request, and is thrown again once every thread has been joined.
    std::exception_ptr failure;
    std::atomic<bool> failed{false};
    const std::function<bool()> halt = [&] { return failed.load() || (stop && stop()); };
    auto work = [&](size_t k) {
      TaskOutcome o;
      try {
        o = runTaskProcess(program_, tasks[k], halt);
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (!failure) failure = std::current_exception();
        failed = true;
        o.stopped = true;
      }
      std::lock_guard<std::mutex> lock(m);
      finished.emplace_back(k, std::move(o));
      cv.notify_all();
    };
    std::unique_lock<std::mutex> lock(m);
    while (true) {
      while (!halt() && running < static_cast<size_t>(jobs_) && !next.empty()) {
        threads.emplace_back(work, next.front());
        next.pop_front();
        ++running;
      }
      while (!finished.empty()) {
        auto [k, o] = std::move(finished.front());
        finished.pop_front();
        --running;
        // A stopped child is no result: its run stays pending and runs again on resume.
        if (o.stopped || (halt() && o.exit_code != 0)) continue;
        lock.unlock();
        std::exception_ptr e;
        try {
          done(tasks[k], o);
        } catch (...) {
          e = std::current_exception();
        }
        lock.lock();
        if (e && !failure) failure = e;
        if (e) failed = true;
      }
      if (running == 0 && (next.empty() || halt())) break;
      cv.wait_for(lock, std::chrono::milliseconds(100));
    }
    lock.unlock();
    for (auto& t : threads) t.join();
    if (failure) std::rethrow_exception(failure);
  }

  int slots() const override { return jobs_; }

 private:
  int jobs_;
  std::string program_;
};

}  // namespace

std::unique_ptr<RunExecutor> makeLocalExecutor(int jobs, std::string program) {
  return std::make_unique<LocalExecutor>(jobs, std::move(program));
}

}  // namespace graintwin::calibrate
