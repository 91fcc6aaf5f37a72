#include "graintwin/ingest/frames.h"

#include <algorithm>
#include <filesystem>
#include <regex>

#include "graintwin/core/error.h"
#include "path_status.h"

namespace graintwin::ingest {

namespace fs = std::filesystem;

namespace {

bool contains(const std::vector<long long>& sorted, long long n) {
  return std::binary_search(sorted.begin(), sorted.end(), n);
}

// Declared-missing frames must be absent, at or after the first frame and, when the count is
// stated, before its end.
void checkDeclaredMissing(const ExperimentManifest& m, const FrameNumbering& n,
                          const std::string& source) {
  const InputLocation at{source, 0, 0, "files.missing_frames"};
  const std::string& pattern = m.files.frames;
  for (long long k : n.missing) {
    if (contains(n.numbers, k))
      GT_INPUT_ERROR(at, "frame " + std::to_string(k) + " is declared missing but " +
                             framePath(pattern, k) + " exists");
    if (k < n.first)
      GT_INPUT_ERROR(at, "frame " + std::to_string(k) + " is before the first frame " +
                             std::to_string(n.first));
    if (m.files.frame_count > 0 && k >= n.first + m.files.frame_count)
      GT_INPUT_ERROR(at, "frame " + std::to_string(k) + " is after the last frame " +
                             std::to_string(n.first + m.files.frame_count - 1) +
                             " (files.frame_count = " + std::to_string(m.files.frame_count) + ")");
  }
}

// With files.frame_count stated, no frame after first + count - 1.
void checkNoneAfterCount(const ExperimentManifest& m, const FrameNumbering& n,
                         const std::string& source) {
  const long long count = m.files.frame_count;
  if (count <= 0 || n.numbers.back() < n.first + count) return;
  const long long present = static_cast<long long>(n.numbers.size() + n.missing.size());
  GT_INPUT_ERROR((InputLocation{source, 0, 0, "files.frame_count"}),
                 "files.frame_count = " + std::to_string(count) + " but the recording has " +
                     std::to_string(present) + " frames (" + framePath(m.files.frames, n.first) +
                     " to " + framePath(m.files.frames, n.numbers.back()) +
                     (n.missing.empty() ? "" : ", declared missing ones included") + ")");
}

void refuseGaps(const ExperimentManifest& m, const FrameNumbering& n, long long last,
                const std::string& source) {
  const FrameRuns gaps = frameGaps(n.first, last, n.numbers, n.missing);
  if (gaps.empty()) return;
  const std::string& pattern = m.files.frames;
  const long long count = framesIn(gaps);
  const std::string what = missingFramesText(pattern, gaps);
  const std::string them = count == 1 ? "it" : "them";
  const std::string declare =
      "; if the camera did not deliver " + them + ", list " + them + " in files.missing_frames";
  if (gaps.front().first > n.numbers.back())  // only at the end: the stated count says so
    GT_INPUT_ERROR((InputLocation{source, 0, 0, "files.frame_count"}),
                   what + " (files.frame_count = " + std::to_string(m.files.frame_count) +
                       " from frame " + std::to_string(n.first) + ")" + declare);
  GT_INPUT_ERROR((InputLocation{source, 0, 0, "files.frames"}),
                 what + " (the sequence runs from " + framePath(pattern, n.first) + " to " +
                     framePath(pattern, last) + ")" + declare);
}

}  // namespace

std::vector<long long> findFrameNumbers(const std::string& directory, const std::string& pattern,
                                        const std::string& manifest_source) {
  const InputLocation at{manifest_source, 0, 0, "files.frames"};
  const fs::path relative(pattern);
  const std::string folder = relative.parent_path().string();
  if (std::regex_replace(folder, std::regex("%%"), "").find('%') != std::string::npos)
    GT_INPUT_ERROR(at, "the frame number (%d) must be in the file name, not in a folder name");
  const fs::path dir = fs::path(directory) / relative.parent_path();
  std::vector<long long> found;
  if (pathType(dir, at) != fs::file_type::directory) return found;
  const std::string name_pattern = relative.filename().string();
  std::error_code error;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    const auto number = frameNumberOf(name_pattern, it->path().filename().string());
    if (number && pathType(it->path(), at) == fs::file_type::regular) found.push_back(*number);
  }
  if (error)
    GT_INPUT_ERROR(at, "cannot list the frames' folder " + dir.string() + ": " + error.message());
  std::sort(found.begin(), found.end());
  return found;
}

FrameNumbering checkFrameNumbering(const ExperimentManifest& m, const std::vector<long long>& found,
                                   const std::string& source) {
  FrameNumbering n;
  n.missing = m.files.missing_frames;
  std::sort(n.missing.begin(), n.missing.end());
  const bool zero = contains(found, 0) || contains(n.missing, 0);
  n.first = m.files.first_frame >= 0 ? m.files.first_frame : (zero ? 0 : 1);
  for (long long k : found)
    if (k >= n.first) n.numbers.push_back(k);
  if (n.numbers.empty())
    GT_INPUT_ERROR((InputLocation{source, 0, 0, "files.frames"}),
                   "no frame found: " + framePath(m.files.frames, n.first) + " does not exist");
  checkDeclaredMissing(m, n, source);
  checkNoneAfterCount(m, n, source);
  long long last = n.numbers.back();
  if (m.files.frame_count > 0)
    last = n.first + m.files.frame_count - 1;
  else if (!n.missing.empty())
    last = std::max(last, n.missing.back());
  refuseGaps(m, n, last, source);
  return n;
}

std::string missingFramesWarning(const std::string& pattern, const FrameNumbering& n) {
  if (n.missing.empty()) return "";
  return std::to_string(n.missing.size()) + " frame" + (n.missing.size() == 1 ? " is" : "s are") +
         " missing from the recording, as files.missing_frames says: " +
         describeFrames(pattern, frameRunsOf(n.missing)) +
         "; the other frames keep their times (frame number - " + std::to_string(n.first) +
         ") / fps";
}

}  // namespace graintwin::ingest
