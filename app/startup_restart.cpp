#include "startup_restart.h"

#include <sys/auxv.h>
#include <unistd.h>

#include <cstdlib>
#include <string_view>

#include "huge_page_heap.h"
#include "openmp_wait_policy.h"

namespace graintwin::app {

void restartWithStartupSettings(char** argv) {
  if (std::getenv(kRestartedMarker)) {  // this is the restarted image
    unsetenv(kRestartedMarker);
    return;
  }
  if (getauxval(AT_SECURE) != 0) return;
  const bool spin_added = applyOpenMpWaitPolicy();
  const bool heap_added = requestHugePageHeap();
  if (!spin_added && !heap_added) return;
  if (setenv(kRestartedMarker, "1", 1) != 0) return;
  execv("/proc/self/exe", argv);
  unsetenv(kRestartedMarker);  // exec failed (no /proc, say): go on as we are
}

bool commandSimulates(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a.starts_with('-')) continue;  // an option before the command (--help, --version)
    for (const std::string_view c :
         {"sim", "cor-search", "bench", "twin", "make-synthetic", "calibrate"})
      if (a == c) return true;
    return false;
  }
  return false;
}

}  // namespace graintwin::app
