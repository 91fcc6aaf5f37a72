#include "huge_page_heap.h"

#ifdef __GLIBC__
#include <gnu/libc-version.h>
#endif

#include <charconv>
#include <cstdlib>
#include <fstream>

namespace graintwin::app {

bool hugePageModeIsMadvise(std::string_view modes) {
  return modes.find("[madvise]") != std::string_view::npos;
}

bool libcReadsHugeTlbTunable(std::string_view version) {
  int major = 0, minor = 0;
  const char* end = version.data() + version.size();
  const auto [dot, e1] = std::from_chars(version.data(), end, major);
  if (e1 != std::errc{} || dot == end || *dot != '.') return false;
  if (std::from_chars(dot + 1, end, minor).ec != std::errc{}) return false;
  return major > 2 || (major == 2 && minor >= 35);
}

std::string withHugeTlbTunable(std::string_view current) {
  std::string value(current);
  if (!value.empty()) value += ':';
  return value + kHugeTlbTunable + "=1";
}

bool requestHugePageHeap() {
#ifdef __GLIBC__
  const char* opt_out = std::getenv("GRAINTWIN_HUGE_PAGES");
  if ((opt_out && std::string_view(opt_out) == "0") || std::getenv("LD_PRELOAD")) return false;
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  const std::string_view current = tunables ? tunables : "";
  if (current.find(kHugeTlbTunable) != std::string_view::npos) return false;  // the user's
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  if (!std::getline(in, modes) || !hugePageModeIsMadvise(modes) ||
      !libcReadsHugeTlbTunable(gnu_get_libc_version()))
    return false;
  return setenv("GLIBC_TUNABLES", withHugeTlbTunable(current).c_str(), 1) == 0;
#else
  return false;  // another C library: no such tunable
#endif
}

}  // namespace graintwin::app
