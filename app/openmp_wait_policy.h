// How long idle OpenMP threads spin before they sleep. libgomp's default (300,000 spins) suits
// a machine of its own: the threads meet again within microseconds, and sleeping between the
// parallel loops of a step would cost more (settle10k, 2 threads, quiet 2-core machine: 3.3 s
// with the default, 7.1 s with 1,000 spins). On a machine already busy, the spinning threads
// take the cores from the very thread they wait for: the same case at load average 6 took 9.8 s
// with the default and 0.9 s with 1,000 spins (one thread: 0.8 s). So when other processes keep
// at least half a core busy as graintwin starts (sampled from /proc/stat over kBusySampleMs:
// the load average would count graintwin's own previous run), it asks for the short spin,
// unless the user set OMP_WAIT_POLICY or GOMP_SPINCOUNT. libgomp reads them once, as it loads
// before main(), so the program sets the variable and starts again (startup_restart.h).
#pragma once

namespace graintwin::app {

inline constexpr const char* kBusySpinCount = "1000";
inline constexpr double kBusyCores = 0.5;  // cores used by others that make the machine busy
inline constexpr int kBusySampleMs = 50;   // ms, length of the /proc/stat sample

// Sets GOMP_SPINCOUNT = kBusySpinCount and returns true, for a re-execution, when the machine is
// busy and neither variable is set; otherwise returns false.
bool applyOpenMpWaitPolicy();

}  // namespace graintwin::app
