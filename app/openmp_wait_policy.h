// How long idle OpenMP threads spin before they sleep. libgomp's default (300,000 spins, some
// milliseconds) suits a machine of its own; on a shared or oversubscribed one the spinning
// threads take the cores from the very thread they wait for, and a 2-thread DEM step became
// 18x slower than one thread (bench settle10k at load 6). graintwin therefore starts with a
// short spin (kDefaultSpinCount, tens of microseconds: longer than the gaps between the
// parallel loops of a step, so a quiet machine loses nothing) unless the user set
// OMP_WAIT_POLICY or GOMP_SPINCOUNT. libgomp reads them once, as it loads before main(), so
// the program sets the variable and re-executes itself, once.
#pragma once

namespace graintwin::app {

inline constexpr const char* kDefaultSpinCount = "1000";

// Re-executes the program with GOMP_SPINCOUNT = kDefaultSpinCount when neither variable is
// set; returns (and the program goes on with libgomp's defaults) if that is not possible.
void applyOpenMpWaitPolicy(char** argv);

}  // namespace graintwin::app
