// A 64-bit FNV-1a hash over the exact bytes of arrays, for determinism and restart tests.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace graintwin {

class StateHash {
 public:
  void add(std::span<const double> values);
  void add(std::span<const std::int64_t> values);
  void addBytes(const void* data, size_t bytes);
  std::uint64_t value() const { return h_; }
  std::string hex() const;

 private:
  std::uint64_t h_ = 14695981039346656037ull;
};

}  // namespace graintwin
