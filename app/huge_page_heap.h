// Transparent huge pages for the heap. A step walks every particle and contact array, tens of
// MiB in a 20,000-particle bed; on 4 KiB pages their address translations overflow the TLB,
// and the page walks cost clumps10k ~5 % and the 0.25 s hopper ~4 % of their time (one thread,
// alternated runs; settle10k, whose arrays nearly fit, ~1.5 %). glibc (2.35 on) backs its heap
// with huge pages when the tunable glibc.malloc.hugetlb=1 is set, but reads it once, before
// main(): so the program sets it and re-executes itself (as for the OpenMP spin,
// openmp_wait_policy.h). Peak memory is unchanged (bench memory: 0.58 vs 0.59 kB/particle).
#pragma once

namespace graintwin::app {

// Adds glibc.malloc.hugetlb=1 to GLIBC_TUNABLES and returns true, for a re-execution, when the
// kernel offers transparent huge pages ("always" or "madvise"), the C library reads the tunable,
// the user has not set it, and GRAINTWIN_HUGE_PAGES is not "0" (the opt-out). Otherwise leaves
// the environment as it is and returns false.
bool requestHugePageHeap();

}  // namespace graintwin::app
