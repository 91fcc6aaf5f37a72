// The file names of a numbered frame sequence ("frames/frame_%04d.png") and the gaps in its
// numbering: the pure part of ingest's recording check (ingest/frames.h) and of vision's
// sequence reader (vision/frame_source.h), so that both name missing frames alike.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace graintwin {

// Whether `pattern` holds exactly one %d or %0Nd conversion (N of 1 or 2 digits) and no other
// '%' ("%%" is a literal percent).
bool isFramePattern(const std::string& pattern);

// `pattern` (isFramePattern) with its conversion replaced by `index`.
std::string framePath(const std::string& pattern, long long index);

// The frame number of `file` under `pattern`, or none when framePath(pattern, n) is not `file`
// for any n in [0, 10^9].
std::optional<long long> frameNumberOf(const std::string& pattern, const std::string& file);

using FrameRuns = std::vector<std::pair<long long, long long>>;  // [first, last] frame numbers

// Consecutive runs of `numbers` (increasing).
FrameRuns frameRunsOf(const std::vector<long long>& numbers);
// Frames in `runs`.
long long framesIn(const FrameRuns& runs);
// The runs of numbers in [first, last] in neither `present` nor `declared_missing` (both
// increasing); as runs, so that a stray number far beyond the sequence costs no memory.
FrameRuns frameGaps(long long first, long long last, const std::vector<long long>& present,
                    const std::vector<long long>& declared_missing = {});

// "frames/frame_0007.png (frame 7)", "frames/frame_0007.png .. frames/frame_0009.png (frames
// 7-9)", joined with ", "; the first 8 runs, then how many more.
std::string describeFrames(const std::string& pattern, const FrameRuns& runs);
// "3 frames are missing from the recording: " + describeFrames (`gaps` not empty).
std::string missingFramesText(const std::string& pattern, const FrameRuns& gaps);

}  // namespace graintwin
