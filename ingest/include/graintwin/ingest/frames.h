// High-speed frames of an experiment: the files of an image-sequence pattern, their frame
// numbers, and the numbering checked against the manifest (docs/manifest.md, [files]).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "graintwin/core/frame_numbering.h"
#include "graintwin/ingest/manifest.h"

namespace graintwin::ingest {

// The frames of a recording as numbered by the camera. Frame number n was taken at
// (n - first) / fps on the recording's clock, whether or not the frames before it exist.
struct FrameNumbering {
  long long first = 0;             // number of the recording's first frame (time 0)
  std::vector<long long> numbers;  // of the frames present, increasing
  std::vector<long long> missing;  // declared missing (files.missing_frames), increasing
};

// The frame names of a pattern (core/frame_numbering.h): framePath(pattern, n) and
// frameNumberOf(pattern, file), `file` a path relative to the experiment folder.
using graintwin::frameNumberOf;
using graintwin::framePath;

// The numbers of the files in `directory` that the pattern names, increasing. The conversion
// must be in the file name, not in a folder name. InputError (at `manifest_source`, key
// files.frames) when the frames' folder cannot be listed.
std::vector<long long> findFrameNumbers(const std::string& directory, const std::string& pattern,
                                        const std::string& manifest_source);

// Checks the frame numbers `found` (those below the first frame are ignored) against the
// manifest: no gap unless the gap is declared in files.missing_frames, no declared-missing
// frame present, the count files.frame_count when stated (first .. first + count - 1, missing
// ones included). InputErrors name `source` (the manifest, or the record's /manifest) and the
// key, and the missing frames' file names.
FrameNumbering checkFrameNumbering(const ExperimentManifest& manifest,
                                   const std::vector<long long>& found, const std::string& source);

// The warning that frames are declared missing ("" when none are): names their files.
std::string missingFramesWarning(const std::string& pattern, const FrameNumbering& numbering);

// Every frame decodes, with 8- or 16-bit pixels; the first has the manifest's resolution (when
// expected_width > 0), the others the first's size and pixel type. InputError naming the file.
void checkFrameImages(const std::string& directory, const std::vector<std::string>& files,
                      int expected_width, int expected_height);

}  // namespace graintwin::ingest
