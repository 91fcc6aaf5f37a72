#include "openmp_wait_policy.h"

#include <unistd.h>

#include <cstdlib>

namespace graintwin::app {

void applyOpenMpWaitPolicy(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;
  if (setenv("GOMP_SPINCOUNT", kDefaultSpinCount, 1) != 0) return;
  execv("/proc/self/exe", argv);
  // Still here: exec failed (no /proc). The variable stays set for child processes.
}

}  // namespace graintwin::app
