// The OpenCV plugin's entry points, loaded once on first use.
#pragma once

#include "opencv_io_abi.h"

namespace graintwin::imageio {

struct OpenCvIo {
  GtImdecode imdecode = nullptr;
  GtImencode imencode = nullptr;
  GtOpenVideoReader open_reader = nullptr;
  GtOpenVideoWriter open_writer = nullptr;
};

// Loads libgraintwin_opencv_io.so from, in turn: $GRAINTWIN_OPENCV_IO (a file), the program's
// folder's ../lib/graintwin/ (an installed tree) and the program's folder itself, the install
// prefix's lib/graintwin/, the build tree. Throws Error naming the places tried.
const OpenCvIo& openCvIo();
bool openCvIoWasLoaded();

}  // namespace graintwin::imageio
