// Reads a manifest's [camera] table (keys documented in docs/vision.md and docs/manifest.md).
#pragma once

#include "graintwin/core/config.h"
#include "graintwin/vision/camera.h"

namespace graintwin::vision {

// Parses the camera table. Relative paths (scale_target.image) are resolved against
// `base_dir`. Unknown keys, both px_per_mm and mm_per_px, and out-of-range values are
// InputErrors located in the manifest.
CameraModel cameraFromConfig(const ConfigTable& camera, const std::string& base_dir = "");

// Reads the [camera] table of a manifest file (the other tables are left to their readers).
CameraModel cameraFromManifest(const std::string& manifest_path);

}  // namespace graintwin::vision
