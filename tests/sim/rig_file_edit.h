// Rig and material files edited for error tests: a bundled file with one line replaced,
// written to a temporary file, and the line an error should point at.
#pragma once

#include <unistd.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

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

}  // namespace graintwin::test
