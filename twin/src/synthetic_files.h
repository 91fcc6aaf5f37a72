// What both synthetic recordings (slump and hopper) write beside their data.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "graintwin/twin/slump_capture.h"

namespace graintwin::twin {

// The folder a recording is written to: a temporary folder beside the target, renamed onto it
// once every file is written, so the target never holds a half-written recording or files of
// an earlier one. The target may be missing, empty, or an earlier make-synthetic recording
// (its manifest.toml says so), which is then replaced as a whole; any other existing path is
// refused (InputError naming -o) when the RecordingFolder is made, before the simulation.
class RecordingFolder {
 public:
  explicit RecordingFolder(const std::string& target);
  ~RecordingFolder();  // removes the temporary folder unless committed
  RecordingFolder(const RecordingFolder&) = delete;
  RecordingFolder& operator=(const RecordingFolder&) = delete;

  // Where to write the files.
  const std::filesystem::path& path() const { return temp_; }
  // Puts the recording in place of the target.
  void commit();

 private:
  std::filesystem::path target_, temp_;
  bool committed_ = false;
};

// The rig or material file as run: the file with its routed overrides ("rig:..." or
// "material:..." as `prefix` says) applied, as TOML text.
std::string resolvedToml(const std::string& path, const std::vector<std::string>& routed,
                         const std::string& prefix);

// The inputs' plausibility warnings (rig_plausibility.h): each told to `warn` (may be empty),
// before the run.
void tellInputWarnings(const WarningSink& warn, const std::vector<std::string>& warnings);
// They come first in truth.json's "warnings" (created when missing), and one README row each.
void addInputWarnings(nlohmann::json& truth, const std::vector<std::string>& warnings);
std::string warningRows(const std::vector<std::string>& warnings);

}  // namespace graintwin::twin
