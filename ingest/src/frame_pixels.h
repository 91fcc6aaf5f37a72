// Decoding frames into the record (private to ingest; OpenCV imgcodecs).
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace graintwin::ingest {

// Decodes every frame (8- or 16-bit, 1, 3 or 4 channels, all the same size and type) into
// parent/<name>: frames x height x width x channels, one chunk per frame, deflated.
// Returns the shape. Throws InputError naming the frame that does not decode or differs.
std::vector<std::uint64_t> writeFramePixels(hid_t parent, const std::string& name,
                                            const std::string& directory,
                                            const std::vector<std::string>& files,
                                            int expected_width, int expected_height);

// Checks parent/<name> (frames x height x width x channels, 8- or 16-bit) against the frame
// list and the manifest's resolution, and reads every frame: InputError naming the object.
void checkFramePixelsDataset(hid_t parent, const std::string& name, size_t frames,
                             int expected_width, int expected_height);

// Frame `index` of parent/<name> as bytes (row-major, channels interleaved).
std::vector<std::uint8_t> readFramePixels(hid_t parent, const std::string& name, size_t index);

}  // namespace graintwin::ingest
