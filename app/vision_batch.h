// `graintwin vision profile DIR_OR_GLOB ... -o OUT_DIR`: many photos in one process, on all
// cores (OpenMP, one photo per thread), one JSON and one overlay per photo in OUT_DIR and a
// summary.csv with a row per photo (docs/vision.md, "Batches").
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace graintwin::app {

// The photos the arguments name, in order: a folder gives its image files (png, jpg, jpeg, tif,
// tiff, bmp; sorted by name), a pattern with * ? or [ the files it matches (sorted), a file
// itself. Throws InputError naming the argument that gives none, and two photos that would
// write the same output names (the same file name in two folders).
std::vector<std::string> batchPhotos(const std::vector<std::string>& args);

// Whether the arguments ask for a batch: more than one, a folder, or a pattern.
bool isBatch(const std::vector<std::string>& args);

// Output names of one photo in the batch folder: OUT_DIR/NAME.json and OUT_DIR/NAME_overlay.png.
struct BatchOutputs {
  std::string json, overlay;
};
BatchOutputs batchOutputs(const std::string& out_dir, const std::string& photo);

// Measures every photo with `measure` (which writes that photo's overlay and returns its JSON;
// it throws InputError to refuse the photo), in parallel; writes each photo's JSON (a refused
// one has its angles null and the refusal under "error") and OUT_DIR/summary.csv, all atomically.
// Returns the number of photos refused; throws Error after writing everything when a photo failed
// otherwise.
int runBatch(const std::vector<std::string>& photos, const std::string& out_dir,
             const std::function<nlohmann::json(const std::string& photo, const BatchOutputs& out)>&
                 measure);

}  // namespace graintwin::app
