// The bytes a run keeps for its checkpoint besides the engine's state: the current phase of a
// run (run_driver.h) and the state a rig's phases keep (release time, fill measurement,
// counters). Plain values and arrays of them, in the order written; reading past the end, or
// leaving bytes unread, is a damaged checkpoint (InputError naming `source`).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "graintwin/core/error.h"

namespace graintwin::sim {

class StateBytesWriter {
 public:
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    pod<std::uint64_t>(v.size());
    bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void str(const std::string& s) {
    pod<std::uint64_t>(s.size());
    bytes_.append(s);
  }
  void strings(const std::vector<std::string>& list) {
    pod<std::uint64_t>(list.size());
    for (const auto& s : list) str(s);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class StateBytesReader {
 public:
  StateBytesReader(const std::string& bytes, std::string source)
      : bytes_(bytes), source_(std::move(source)) {}
  template <class T>
  void pod(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    std::memcpy(&v, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
  }
  template <class T>
  void vec(std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    std::uint64_t n = 0;
    pod(n);
    if (n > (bytes_.size() - at_) / sizeof(T)) fail("an array runs past the end");
    v.resize(n);
    std::memcpy(v.data(), bytes_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
  }
  void str(std::string& s) {
    std::uint64_t n = 0;
    pod(n);
    need(n);
    s.assign(bytes_, at_, n);
    at_ += n;
  }
  void strings(std::vector<std::string>& list) {
    std::uint64_t n = 0;
    pod(n);
    if (n > bytes_.size() - at_) fail("a list runs past the end");
    list.resize(n);
    for (auto& s : list) str(s);
  }
  // Call once everything is read.
  void end() const {
    if (at_ != bytes_.size()) fail("unread bytes after the run state");
  }
  [[noreturn]] void fail(const std::string& what) const {
    GT_INPUT_ERROR((InputLocation{source_, 0, 0, "run state"}), "corrupt checkpoint: " + what);
  }

 private:
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - at_) fail("the run state is truncated");
  }
  const std::string& bytes_;
  std::string source_;
  size_t at_ = 0;
};

}  // namespace graintwin::sim
