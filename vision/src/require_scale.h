// The one refusal for a measurement that needs millimetres but has no pixel scale.
#pragma once

#include "graintwin/vision/camera.h"
#include "input_location.h"

namespace graintwin::vision {

inline void requireScale(const CameraModel& camera) {
  if (!camera.mapping.valid())
    GT_INPUT_ERROR(atKey("camera.mm_per_px"),
                   "no scale given or found: set camera.mm_per_px, a camera.scale_reference or "
                   "--scale PX_PER_MM");
}

}  // namespace graintwin::vision
