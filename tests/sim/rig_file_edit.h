// Rig and material files edited for error tests: a bundled file with one line replaced,
// written to a temporary file, and the line an error should point at.
#pragma once

#include <unistd.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../input_error_of.h"
#include "graintwin/core/error.h"

namespace graintwin::test {

inline std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// `path`'s text with the first line matching `pattern` replaced (or removed when empty).
inline std::string edited(const std::string& path, const std::string& pattern,
                          const std::string& with) {
  std::istringstream in(readText(path));
  std::ostringstream out;
  std::string line;
  bool done = false;
  while (std::getline(in, line)) {
    if (!done && std::regex_search(line, std::regex(pattern))) {
      done = true;
      if (!with.empty()) out << with << "\n";
      continue;
    }
    out << line << "\n";
  }
  REQUIRE(done);
  return out.str();
}

// Writes `text` to a per-process temporary file named after `name`; returns its path.
inline std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/graintwin-test-rigs-" + std::to_string(::getpid()) + "-" + name;
  std::ofstream(path) << text;
  return path;
}

// 1-based line of the first line of `text` starting with `prefix` (after spaces); -1: none.
inline int lineOf(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const size_t first = line.find_first_not_of(' ');
    if (first != std::string::npos && line.substr(first).rfind(prefix, 0) == 0) return n;
  }
  return -1;
}

// One edit of a bundled file and where the error it causes must point.
struct FieldErrorCase {
  const char* line_pattern;  // regex of the line to replace
  const char* replacement;   // "" removes it
  const char* key;           // the dotted key the error must name
  const char* line_prefix;   // the line it must point at (its start); "": the `table` line
  const char* table = "";    // the table header, for a missing key
};

using testing::inputErrorOf;  // the InputError `f` throws (a test failure when none)

// For each case: the bundled file edited, written to `temp_name`, loaded by `load(path)`; the
// error must name that file, the key and the line, and the message start with "path:line".
inline void checkFieldErrors(const std::string& bundled, const std::string& temp_name,
                             const std::function<void(const std::string&)>& load,
                             const std::vector<FieldErrorCase>& cases) {
  for (const FieldErrorCase& c : cases) {
    const std::string text = edited(bundled, c.line_pattern, c.replacement);
    const std::string path = writeTemp(temp_name, text);
    INFO(c.key);
    const InputError e = inputErrorOf([&] { load(path); });
    const std::string message = e.what();
    INFO(c.key << ": " << message);
    CHECK(e.location().file == path);
    CHECK(e.location().key == c.key);
    const int line = lineOf(text, std::string(c.line_prefix).empty() ? c.table : c.line_prefix);
    CHECK(e.location().line == line);
    CHECK(message.find(path + ":" + std::to_string(line)) == 0);
  }
}

}  // namespace graintwin::test
