#include "graintwin/core/error.h"

namespace graintwin {

std::string InputLocation::describe() const {
  std::string out = file;
  if (line > 0) {
    out.append(out.empty() ? "line " : ":");
    out.append(std::to_string(line));
    if (column > 0) {
      out.append(":");
      out.append(std::to_string(column));
    }
  }
  if (!key.empty()) {
    if (!out.empty()) out.append(": ");
    out.append("'");
    out.append(key);
    out.append("'");
  }
  return out;
}

Error::Error(const std::string& message, CodeLocation where)
    : std::runtime_error(message), where_(where) {}

namespace {
std::string withLocation(const InputLocation& location, const std::string& message) {
  const std::string prefix = location.describe();
  return prefix.empty() ? message : prefix + ": " + message;
}
}  // namespace

InputError::InputError(InputLocation location, const std::string& message, CodeLocation where)
    : Error(withLocation(location, message), where),
      location_(std::move(location)),
      detail_(message) {}

}  // namespace graintwin
