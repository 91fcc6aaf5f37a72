#include "openmp_wait_policy.h"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

namespace graintwin::app {

namespace {

struct CpuTimes {
  double busy = 0, total = 0;  // clock ticks since boot over all cores
};

// The aggregate "cpu" line of /proc/stat; total 0 when it cannot be read.
CpuTimes readCpuTimes() {
  std::ifstream in("/proc/stat");
  std::string label;
  CpuTimes t;
  if (!(in >> label) || label != "cpu") return t;
  double v[8] = {};  // user nice system idle iowait irq softirq steal
  for (double& x : v)
    if (!(in >> x)) return {};
  for (double x : v) t.total += x;
  t.busy = t.total - v[3] - v[4];
  return t;
}

// Cores kept busy by other processes over a short sample (this process is still idle), or -1.
double busyCores(long cores) {
  const CpuTimes a = readCpuTimes();
  std::this_thread::sleep_for(std::chrono::milliseconds(kBusySampleMs));
  const CpuTimes b = readCpuTimes();
  if (a.total <= 0 || b.total <= a.total) return -1;
  return cores * (b.busy - a.busy) / (b.total - a.total);
}

}  // namespace

bool applyOpenMpWaitPolicy() {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return false;
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  if (cores < 2 || busyCores(cores) < kBusyCores) return false;  // quiet: libgomp's default
  return setenv("GOMP_SPINCOUNT", kBusySpinCount, 1) == 0;
}

}  // namespace graintwin::app
