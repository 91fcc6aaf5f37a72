// `graintwin ingest`: an experiment folder (manifest.toml + recordings) in, one validated
// experiment record out.
#pragma once

#include <string>

#include "graintwin/ingest/record.h"

namespace graintwin::ingest {

// The manifest file name looked for in an experiment folder.
inline constexpr const char* kManifestFileName = "manifest.toml";
// The empty rig, beside the frames (docs/twin.md): the twin's background subtraction.
inline constexpr const char* kBackgroundFileName = "background.png";

// Reads EXPERIMENT_DIR/manifest.toml and every file it names, converts, analyses and returns
// the record (not yet written). Throws InputError for bad input.
ExperimentRecord buildRecord(const std::string& experiment_dir);

// buildRecord() and writeRecord() to `output` (atomically). Returns the record written.
ExperimentRecord ingestExperiment(const std::string& experiment_dir, const std::string& output);

// `dir` made absolute and normal (symbolic links resolved where it exists); `dir` itself when
// that fails.
std::string absoluteFolder(const std::string& dir);

}  // namespace graintwin::ingest
