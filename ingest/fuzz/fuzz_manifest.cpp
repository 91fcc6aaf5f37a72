// libFuzzer target: the experiment manifest reader on arbitrary bytes. Bad input may only
// raise InputError.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "graintwin/core/error.h"
#include "graintwin/ingest/manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    graintwin::ingest::parseManifest(text, "fuzz.toml");
  } catch (const graintwin::InputError&) {
  }
  return 0;
}
