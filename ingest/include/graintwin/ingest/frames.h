// High-speed frames of an experiment: the files of an image-sequence pattern, in order.
#pragma once

#include <string>
#include <vector>

namespace graintwin::ingest {

// Paths (relative to `directory`) of pattern % index for index = first, first + 1, ... up to
// the first missing one. `first` = -1 starts at 0 or at 1, whichever exists. Throws InputError
// (at `manifest_source`, key files.frames) when no frame exists.
std::vector<std::string> listFrames(const std::string& directory, const std::string& pattern,
                                    int first, const std::string& manifest_source);

// pattern with its %d / %0Nd conversion replaced by `index`.
std::string framePath(const std::string& pattern, long long index);

}  // namespace graintwin::ingest
