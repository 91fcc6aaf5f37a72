// Transparent huge pages for the heap. A step walks every particle and contact array: ~12 MiB
// in a 20,000-particle bed (0.59 kB per particle), against the few MiB of addresses the TLB
// holds on 4 KiB pages, so the page walks cost time. glibc (2.35 on) backs its heap with huge
// pages when the tunable glibc.malloc.hugetlb=1 is set and the kernel's mode is "madvise" (with
// "always" the kernel uses them anyway and glibc ignores the tunable), but reads it once, before
// main(): the program sets it and starts again (startup_restart.h). Measured (1 thread, 2,000
// steps, 3 alternated rounds, medians): clumps10k -8 %, settle20k -6 %, settle10k -4 %; the
// 0.25 s hopper (2 threads) -4 %; peak memory unchanged (bench memory 0.58 vs 0.59 kB/particle).
// The cost: a page fault may compact memory to find a huge page, which can stall on a host whose
// memory is fragmented; GRAINTWIN_HUGE_PAGES=0 turns the request off.
#pragma once

#include <string>
#include <string_view>

namespace graintwin::app {

inline constexpr const char* kHugeTlbTunable = "glibc.malloc.hugetlb";

// Whether the kernel's mode line (/sys/kernel/mm/transparent_hugepage/enabled, e.g.
// "always [madvise] never") selects "madvise", the one mode in which the tunable acts.
bool hugePageModeIsMadvise(std::string_view modes);
// Whether a glibc of this version string ("2.36") reads the tunable (2.35 and later).
bool libcReadsHugeTlbTunable(std::string_view version);
// GLIBC_TUNABLES's value `current` with glibc.malloc.hugetlb=1 added after the user's own.
std::string withHugeTlbTunable(std::string_view current);

// Sets GLIBC_TUNABLES to withHugeTlbTunable() and returns true, for a restart, when the kernel
// is in "madvise" mode, the C library reads the tunable, no allocator is preloaded (LD_PRELOAD:
// it would not be glibc's malloc), the user has not set the tunable, and GRAINTWIN_HUGE_PAGES is
// not "0". Otherwise leaves the environment as it is and returns false.
bool requestHugePageHeap();

}  // namespace graintwin::app
