#include "graintwin/core/frame_numbering.h"

#include <algorithm>
#include <cctype>
#include <iterator>
#include <regex>
#include <sstream>

#include "graintwin/core/error.h"

namespace graintwin {

namespace {

constexpr long long kMaxFrameNumber = 1000000000;
constexpr size_t kRangesShown = 8;

bool contains(const std::vector<long long>& sorted, long long n) {
  return std::binary_search(sorted.begin(), sorted.end(), n);
}

}  // namespace

bool isFramePattern(const std::string& pattern) {
  std::string rest = std::regex_replace(pattern, std::regex("%%"), "");
  const std::regex conversion("%(0[1-9][0-9]?)?d");
  const auto count = std::distance(std::sregex_iterator(rest.begin(), rest.end(), conversion),
                                   std::sregex_iterator());
  rest = std::regex_replace(rest, conversion, "");
  return count == 1 && rest.find('%') == std::string::npos;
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

std::optional<long long> frameNumberOf(const std::string& pattern, const std::string& file) {
  // Each run of digits in the name is a candidate; the one that prints back as `file` is it.
  for (size_t i = 0; i < file.size();) {
    if (!std::isdigit(static_cast<unsigned char>(file[i]))) {
      ++i;
      continue;
    }
    size_t end = i;
    while (end < file.size() && std::isdigit(static_cast<unsigned char>(file[end]))) ++end;
    if (end - i <= 10) {
      const long long n = std::stoll(file.substr(i, end - i));
      if (n <= kMaxFrameNumber && framePath(pattern, n) == file) return n;
    }
    i = end;
  }
  return std::nullopt;
}

FrameRuns frameRunsOf(const std::vector<long long>& numbers) {
  FrameRuns runs;
  for (long long n : numbers) {
    if (!runs.empty() && runs.back().second + 1 == n)
      runs.back().second = n;
    else
      runs.push_back({n, n});
  }
  return runs;
}

long long framesIn(const FrameRuns& runs) {
  long long count = 0;
  for (const auto& [a, b] : runs) count += b - a + 1;
  return count;
}

FrameRuns frameGaps(long long first, long long last, const std::vector<long long>& present,
                    const std::vector<long long>& declared_missing) {
  FrameRuns gaps;
  for (long long k = first; k <= last; ++k) {
    if (contains(present, k) || contains(declared_missing, k)) continue;
    if (!gaps.empty() && gaps.back().second + 1 == k)
      gaps.back().second = k;
    else
      gaps.push_back({k, k});
  }
  return gaps;
}

std::string describeFrames(const std::string& pattern, const FrameRuns& runs) {
  std::ostringstream s;
  for (size_t i = 0; i < runs.size() && i < kRangesShown; ++i) {
    const auto [a, b] = runs[i];
    s << (i ? ", " : "") << framePath(pattern, a);
    if (a == b)
      s << " (frame " << a << ")";
    else
      s << " .. " << framePath(pattern, b) << " (frames " << a << "-" << b << ")";
  }
  if (runs.size() > kRangesShown) s << " and " << runs.size() - kRangesShown << " more runs";
  return s.str();
}

std::string missingFramesText(const std::string& pattern, const FrameRuns& gaps) {
  const long long count = framesIn(gaps);
  return std::to_string(count) + " frame" + (count == 1 ? " is" : "s are") +
         " missing from the recording: " + describeFrames(pattern, gaps);
}

}  // namespace graintwin
