#include "graintwin/core/state_hash.h"

#include <cstdio>

namespace graintwin {

void StateHash::addBytes(const void* data, size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < bytes; ++i) {
    h_ ^= p[i];
    h_ *= 1099511628211ull;
  }
}

void StateHash::add(std::span<const double> values) { addBytes(values.data(), values.size_bytes()); }
void StateHash::add(std::span<const std::int64_t> values) {
  addBytes(values.data(), values.size_bytes());
}

std::string StateHash::hex() const {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
  return buf;
}

}  // namespace graintwin
