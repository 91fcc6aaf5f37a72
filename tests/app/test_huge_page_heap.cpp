// app/huge_page_heap.h: when the program asks glibc for a huge-page heap, what it sets, and that
// it leaves the user's own settings alone.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <optional>
#include <string>

#include "huge_page_heap.h"

using namespace graintwin::app;

namespace {

// Sets (or with nullopt removes) an environment variable for the scope, restoring it after.
class ScopedVariable {
 public:
  ScopedVariable(const char* name, std::optional<std::string> value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    set(value);
  }
  ~ScopedVariable() { set(old_); }
  ScopedVariable(const ScopedVariable&) = delete;
  ScopedVariable& operator=(const ScopedVariable&) = delete;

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

}  // namespace

TEST_CASE("the tunable acts only in the kernel's madvise mode", "[app][memory]") {
  CHECK(hugePageModeIsMadvise("always [madvise] never"));
  CHECK_FALSE(hugePageModeIsMadvise("[always] madvise never"));  // the kernel's own choice
  CHECK_FALSE(hugePageModeIsMadvise("always madvise [never]"));
  CHECK_FALSE(hugePageModeIsMadvise(""));
}

TEST_CASE("glibc reads the tunable from 2.35 on", "[app][memory]") {
  CHECK_FALSE(libcReadsHugeTlbTunable("2.34"));
  CHECK(libcReadsHugeTlbTunable("2.35"));
  CHECK(libcReadsHugeTlbTunable("2.36"));
  CHECK(libcReadsHugeTlbTunable("2.39.9000"));
  CHECK(libcReadsHugeTlbTunable("3.0"));
  CHECK_FALSE(libcReadsHugeTlbTunable("2"));
  CHECK_FALSE(libcReadsHugeTlbTunable("x"));
  CHECK_FALSE(libcReadsHugeTlbTunable(""));
}

TEST_CASE("the tunable goes after the user's own tunables", "[app][memory]") {
  CHECK(withHugeTlbTunable("") == "glibc.malloc.hugetlb=1");
  CHECK(withHugeTlbTunable("glibc.malloc.check=0") ==
        "glibc.malloc.check=0:glibc.malloc.hugetlb=1");
}

TEST_CASE("a user's own hugetlb setting, the opt-out and a preloaded allocator are left alone",
          "[app][memory]") {
  {
    const ScopedVariable opt_out("GRAINTWIN_HUGE_PAGES", std::nullopt);
    const ScopedVariable preload("LD_PRELOAD", std::nullopt);
    const ScopedVariable tunables("GLIBC_TUNABLES", "glibc.malloc.hugetlb=0");
    CHECK_FALSE(requestHugePageHeap());
    CHECK(variable("GLIBC_TUNABLES") == "glibc.malloc.hugetlb=0");
  }
  {
    const ScopedVariable opt_out("GRAINTWIN_HUGE_PAGES", "0");
    const ScopedVariable tunables("GLIBC_TUNABLES", std::nullopt);
    CHECK_FALSE(requestHugePageHeap());
    CHECK_FALSE(variable("GLIBC_TUNABLES").has_value());
  }
  {
    const ScopedVariable opt_out("GRAINTWIN_HUGE_PAGES", std::nullopt);
    const ScopedVariable preload("LD_PRELOAD", "libjemalloc.so.2");
    const ScopedVariable tunables("GLIBC_TUNABLES", std::nullopt);
    CHECK_FALSE(requestHugePageHeap());
    CHECK_FALSE(variable("GLIBC_TUNABLES").has_value());
  }
}
