#include "huge_page_heap.h"

#include <gnu/libc-version.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace graintwin::app {

namespace {

// Whether the kernel's transparent huge pages are on for programs that ask ("[always]" or
// "[madvise]" selected, not "[never]").
bool kernelOffersHugePages() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  if (!std::getline(in, modes)) return false;
  return modes.find("[always]") != std::string::npos ||
         modes.find("[madvise]") != std::string::npos;
}

// Whether this C library reads glibc.malloc.hugetlb (glibc 2.35 and later).
bool libcReadsHugeTlbTunable() {
  int major = 0, minor = 0;
  if (std::sscanf(gnu_get_libc_version(), "%d.%d", &major, &minor) != 2) return false;
  return major > 2 || (major == 2 && minor >= 35);
}

}  // namespace

bool requestHugePageHeap() {
  constexpr const char* kTunable = "glibc.malloc.hugetlb";
  const char* opt_out = std::getenv("GRAINTWIN_HUGE_PAGES");
  if (opt_out && std::string(opt_out) == "0") return false;
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  const std::string current = tunables ? tunables : "";
  // Already set (by the user, or by this program before it re-executed itself).
  if (current.find(kTunable) != std::string::npos) return false;
  if (!kernelOffersHugePages() || !libcReadsHugeTlbTunable()) return false;
  const std::string updated = (current.empty() ? "" : current + ":") + kTunable + "=1";
  return setenv("GLIBC_TUNABLES", updated.c_str(), 1) == 0;
}

}  // namespace graintwin::app
