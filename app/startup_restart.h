// Settings that runtime libraries read once, before main(): the OpenMP spin
// (openmp_wait_policy.h) and the huge-page heap (huge_page_heap.h). When either was added to the
// environment, the program starts again with them (execv of /proc/self/exe: the same process,
// pid and arguments), once: the restarted image sees a marker and looks at nothing again, so the
// 50 ms sample of the machine's load is not repeated and no setting glibc drops from the
// environment can make it restart again. Programs run with raised privileges (AT_SECURE) are not
// restarted. To run without a restart (valgrind, a debugger), set GOMP_SPINCOUNT and
// GRAINTWIN_HUGE_PAGES=0.
#pragma once

namespace graintwin::app {

inline constexpr const char* kRestartedMarker = "GRAINTWIN_RESTARTED";

// Applies the settings and restarts the program when one was added; returns when none was, in
// the restarted image, or when the restart failed (the run then goes on with the libraries'
// defaults).
void restartWithStartupSettings(char** argv);

// Whether the command line runs a simulation (sim, cor-search, bench, twin, make-synthetic,
// calibrate): only those gain from the OpenMP spin and the huge-page heap, so only those pay for
// the 50 ms load sample and the second start (--help, vision, ingest, inspect and
// cohesion-estimate start once, at once).
bool commandSimulates(int argc, char** argv);

}  // namespace graintwin::app
