// graintwin bench --case vision: what one frame costs on each vision path and how long the
// program takes to start (docs/performance.md, "Vision").
#pragma once

#include <ostream>

namespace graintwin::app {

// Times background subtraction, Otsu and the adaptive threshold on a drawn 1920 x 1080 photo
// of a pile on a dark plate (one core, `iterations` frames each), then starts this program
// `starts` times for `--help` and for `vision profile` of that photo. One line per path and
// per command on `out`.
void runVisionBench(std::ostream& out, int iterations = 15, int starts = 10);

}  // namespace graintwin::app
