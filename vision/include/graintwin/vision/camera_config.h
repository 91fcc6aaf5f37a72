// Reads a manifest's [camera] table: ingest's keys (fps, resolution_px, roi_px, mm_per_px,
// [camera.scale_reference]) and vision's additions, all documented in docs/vision.md.
#pragma once

#include "graintwin/core/config.h"
#include "graintwin/vision/camera.h"

namespace graintwin::vision {

// Parses the camera table. Relative paths (scale_reference.image) are resolved against
// `base_dir`. Unknown keys, both px_per_mm and mm_per_px, and out-of-range values are
// InputErrors located in the manifest.
CameraModel cameraFromConfig(const ConfigTable& camera, const std::string& base_dir = "");

// Reads the [camera] table of a manifest file (the other tables are left to their readers).
CameraModel cameraFromManifest(const std::string& manifest_path);

}  // namespace graintwin::vision
