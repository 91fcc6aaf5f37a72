#include "graintwin/ingest/frames.h"

#include <filesystem>
#include <regex>

#include "graintwin/core/error.h"
#include "path_status.h"

namespace graintwin::ingest {

namespace {
constexpr long long kMaxFrames = 10000000;
}

std::string framePath(const std::string& pattern, long long index) {
  static const std::regex conversion("%(0([1-9][0-9]?))?d");
  std::smatch match;
  std::string out;
  std::string rest = pattern;
  bool done = false;
  while (!rest.empty()) {
    const size_t percent = rest.find('%');
    if (percent == std::string::npos) {
      out += rest;
      break;
    }
    out += rest.substr(0, percent);
    rest = rest.substr(percent);
    if (rest.size() > 1 && rest[1] == '%') {
      out += '%';
      rest = rest.substr(2);
      continue;
    }
    GT_ASSERT(!done && std::regex_search(rest, match, conversion) && match.position(0) == 0);
    std::string number = std::to_string(index);
    const size_t width = match[2].matched ? std::stoul(match[2].str()) : 0;
    if (number.size() < width) number.insert(0, width - number.size(), '0');
    out += number;
    rest = rest.substr(static_cast<size_t>(match.length(0)));
    done = true;
  }
  return out;
}

std::vector<std::string> listFrames(const std::string& directory, const std::string& pattern,
                                    int first, const std::string& manifest_source) {
  namespace fs = std::filesystem;
  const InputLocation at{manifest_source, 0, 0, "files.frames"};
  const auto present = [&](long long i) {
    return pathType(fs::path(directory) / framePath(pattern, i), at) == fs::file_type::regular;
  };
  long long start = first;
  if (first < 0) start = present(0) ? 0 : 1;
  std::vector<std::string> out;
  for (long long i = start; i < start + kMaxFrames && present(i); ++i)
    out.push_back(framePath(pattern, i));
  if (out.empty())
    GT_INPUT_ERROR((InputLocation{manifest_source, 0, 0, "files.frames"}),
                   "no frame found: " + (fs::path(directory) / framePath(pattern, start)).string() +
                       " does not exist");
  return out;
}

}  // namespace graintwin::ingest
