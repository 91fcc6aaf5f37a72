// Looking at input paths without std::filesystem's throwing calls (private to ingest).
#pragma once

#include <filesystem>
#include <system_error>

#include "graintwin/core/error.h"

namespace graintwin::ingest {

// The type of `path`: file_type::not_found when it does not exist. A path that cannot be looked
// at (a name too long, a symbolic-link loop, no permission) is an InputError at `at`: the
// throwing std::filesystem calls would end the program with exit code 1.
inline std::filesystem::file_type pathType(const std::filesystem::path& path,
                                           const InputLocation& at) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (error && status.type() != std::filesystem::file_type::not_found)
    GT_INPUT_ERROR(at, "cannot access " + path.string() + ": " + error.message());
  return status.type();
}

}  // namespace graintwin::ingest
