// SHA-256 (FIPS 180-4), for the provenance of input files. Streaming: feed bytes with update(),
// read the digest with hexDigest(). Tested against the FIPS 180-4 / NIST example vectors.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace graintwin {

class Sha256 {
 public:
  Sha256();
  void update(const void* data, size_t bytes);
  void update(std::string_view text) { update(text.data(), text.size()); }
  // The 32-byte digest; the object may not be updated afterwards.
  std::array<std::uint8_t, 32> digest();
  // The digest as 64 lower-case hex digits.
  std::string hexDigest();

 private:
  void compress(const std::uint8_t* block);

  std::array<std::uint32_t, 8> state_;
  std::array<std::uint8_t, 64> buffer_{};
  size_t buffered_ = 0;            // bytes waiting in buffer_
  std::uint64_t total_bytes_ = 0;  // bytes fed so far
  bool finished_ = false;
};

// SHA-256 of a string, as hex.
std::string sha256Hex(std::string_view data);
// SHA-256 of a file's bytes, as hex; throws graintwin::InputError when it cannot be read.
std::string sha256File(const std::string& path);

}  // namespace graintwin
