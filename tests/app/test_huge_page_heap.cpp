// app/huge_page_heap.h: when the program asks glibc for a huge-page heap, and that it leaves the
// user's own settings alone.
#include <catch2/catch.hpp>

#include <gnu/libc-version.h>

#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>

#include "huge_page_heap.h"

namespace {

// Sets (or with nullopt removes) an environment variable for the scope, restoring it after.
class ScopedVariable {
 public:
  ScopedVariable(const char* name, std::optional<std::string> value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    set(value);
  }
  ~ScopedVariable() { set(old_); }

 private:
  void set(const std::optional<std::string>& value) {
    if (value)
      setenv(name_, value->c_str(), 1);
    else
      unsetenv(name_);
  }
  const char* name_;
  std::optional<std::string> old_;
};

std::optional<std::string> variable(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::optional<std::string>(v) : std::nullopt;
}

// Read here independently of the code under test: the kernel's mode line, and glibc's version.
bool machineOffersHugePageHeap() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  std::getline(in, modes);
  const bool kernel =
      modes.find("[never]") == std::string::npos &&
      (modes.find("[always]") != std::string::npos || modes.find("[madvise]") != std::string::npos);
  const std::string version = gnu_get_libc_version();  // "2.36"
  const int minor = std::stoi(version.substr(version.find('.') + 1));
  return kernel && (version[0] > '2' || minor >= 35);
}

}  // namespace

TEST_CASE("the huge-page heap is requested after the user's tunables, once", "[app][memory]") {
  const ScopedVariable opt_out("GRAINTWIN_HUGE_PAGES", std::nullopt);
  const ScopedVariable tunables("GLIBC_TUNABLES", "glibc.malloc.check=0");
  const bool offered = machineOffersHugePageHeap();
  CHECK(graintwin::app::requestHugePageHeap() == offered);
  CHECK(variable("GLIBC_TUNABLES") ==
        (offered ? "glibc.malloc.check=0:glibc.malloc.hugetlb=1" : "glibc.malloc.check=0"));
  // As after the re-execution: the tunable is there, nothing more is asked.
  const std::optional<std::string> after = variable("GLIBC_TUNABLES");
  CHECK_FALSE(graintwin::app::requestHugePageHeap());
  CHECK(variable("GLIBC_TUNABLES") == after);
}

TEST_CASE("the huge-page heap is requested with no tunables set", "[app][memory]") {
  const ScopedVariable opt_out("GRAINTWIN_HUGE_PAGES", std::nullopt);
  const ScopedVariable tunables("GLIBC_TUNABLES", std::nullopt);
  const bool offered = machineOffersHugePageHeap();
  CHECK(graintwin::app::requestHugePageHeap() == offered);
  CHECK(variable("GLIBC_TUNABLES") ==
        (offered ? std::optional<std::string>("glibc.malloc.hugetlb=1") : std::nullopt));
}

TEST_CASE("a user's own hugetlb setting and the opt-out are left alone", "[app][memory]") {
  {
    const ScopedVariable opt_out("GRAINTWIN_HUGE_PAGES", std::nullopt);
    const ScopedVariable tunables("GLIBC_TUNABLES", "glibc.malloc.hugetlb=0");
    CHECK_FALSE(graintwin::app::requestHugePageHeap());
    CHECK(variable("GLIBC_TUNABLES") == "glibc.malloc.hugetlb=0");
  }
  {
    const ScopedVariable opt_out("GRAINTWIN_HUGE_PAGES", "0");
    const ScopedVariable tunables("GLIBC_TUNABLES", std::nullopt);
    CHECK_FALSE(graintwin::app::requestHugePageHeap());
    CHECK_FALSE(variable("GLIBC_TUNABLES").has_value());
  }
}
