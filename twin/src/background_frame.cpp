#include "background_frame.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "graintwin/core/sha256.h"
#include "graintwin/ingest/experiment.h"
#include "graintwin/vision/image_io.h"
#include "graintwin/vision/undistorter.h"

namespace graintwin::twin {

namespace fs = std::filesystem;

namespace {

const char* const kOtsu = "Otsu threshold";

fs::path backgroundPath(const ExperimentSource& e) {
  return fs::path(e.folder) / fs::path(e.record.manifest.files.frames).parent_path() /
         ingest::kBackgroundFileName;
}

bool isFile(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error);
}

const ingest::InputFileRecord* ingestedBackground(const ingest::ExperimentRecord& r) {
  for (const auto& input : r.inputs)
    if (input.role == "background") return &input;
  return nullptr;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

BackgroundFrame otsu(const std::string& reason, std::optional<std::string> warning = {}) {
  return {cv::Mat(), {kOtsu, reason}, std::move(warning)};
}

BackgroundFrame subtraction(const ExperimentSource& e, const fs::path& file,
                            const std::string& reason) {
  cv::Mat image = vision::loadImage(file.string());
  if (e.camera.resolution) vision::requireImageSize(image, *e.camera.resolution, file.string());
  return {vision::undistortIfNeeded(e.camera, image),
          {"background subtraction with " + file.string(), reason},
          std::nullopt};
}

// A record that lists its background frame: that file, with its hash, or a warned fallback.
BackgroundFrame listedBackground(const ExperimentSource& e, const ingest::InputFileRecord& listed,
                                 const std::vector<std::string>& tried) {
  const fs::path file = backgroundPath(e);
  if (!isFile(file))
    return otsu("the background frame ingested with the record was not found",
                "the record " + e.path + " was ingested with the background frame " + listed.path +
                    ", which was not found (recording folders tried: " + joined(tried) +
                    "): the segmentation fell back to the Otsu threshold; keep the recording "
                    "folder where it was, or beside the record as it was at ingest");
  if (sha256File(file.string()) != listed.sha256)
    return otsu("the background frame found differs from the one ingested with the record",
                file.string() + " is not the background frame ingested with the record " + e.path +
                    " (its SHA-256 differs): the segmentation fell back to the Otsu "
                    "threshold");
  return subtraction(
      e, file,
      "the background frame ingested with the record (" + listed.path + ", SHA-256 as ingested)");
}

}  // namespace

std::vector<std::string> recordFolderCandidates(const ingest::ExperimentRecord& r,
                                                const std::string& record_path) {
  fs::path record_dir = fs::path(record_path).parent_path();
  if (record_dir.empty()) record_dir = ".";
  std::vector<std::string> out;
  const auto add = [&](const fs::path& folder) {
    const std::string text = folder.lexically_normal().string();
    if (!folder.empty() && std::find(out.begin(), out.end(), text) == out.end())
      out.push_back(text);
  };
  if (!r.source_directory_absolute.empty()) add(r.source_directory_absolute);
  if (!r.source_directory_from_record.empty()) add(record_dir / r.source_directory_from_record);
  add(r.source_directory);
  if (fs::path(r.source_directory).is_relative()) add(record_dir / r.source_directory);
  return out;
}

BackgroundFrame findBackground(const ExperimentSource& e, const std::vector<std::string>& tried) {
  const fs::path file = backgroundPath(e);
  const std::string name = ingest::kBackgroundFileName;
  if (!e.from_record) {
    if (isFile(file)) return subtraction(e, file, name + " beside the frames");
    return otsu("no " + name + " beside the frames (" + file.parent_path().string() + ")");
  }
  if (const ingest::InputFileRecord* listed = ingestedBackground(e.record))
    return listedBackground(e, *listed, tried);
  // Records written before the background was listed: whatever is beside the frames.
  if (isFile(file))
    return subtraction(e, file, name + " beside the frames of the recording folder");
  if (!e.record.source_directory_absolute.empty())
    return otsu("the recording had no " + name + " when it was ingested");
  std::error_code error;
  if (fs::is_directory(e.folder, error))
    return otsu("no " + name + " beside the frames of the recording folder (" +
                file.parent_path().string() + ")");
  return otsu("the recording folder was not found",
              "the folder " + e.record.source_directory + " that the record " + e.path +
                  " was ingested from was not found (tried: " + joined(tried) +
                  "), so its background frame could not be looked for: the segmentation fell "
                  "back to the Otsu threshold");
}

}  // namespace graintwin::twin
