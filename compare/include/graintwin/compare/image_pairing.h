// Pairing the experiment's photos with the rendered simulation at matching times: both
// sequences' clocks are put at 0 on their release frame, and for each requested time the
// nearest frame of each side is taken (the time mismatch is reported).
#pragma once

#include <vector>

#include "graintwin/compare/observables.h"

namespace graintwin::compare {

struct ImagePair {
  double time = 0;        // s after the release, the requested time
  ImageFrame experiment;  // nearest experiment frame (time: after the release)
  ImageFrame simulation;  // nearest simulation frame (time: after the release)
  double mismatch = 0;    // s, |t_experiment - t_simulation| of the two frames
};

// Frame times after the release: time - release_time (release_time 0 when absent).
std::vector<double> timesAfterRelease(const ImageSequence& sequence);

// One pair per requested time (s after the release); when `times` is empty, one per experiment
// frame, at most `max_pairs` spread evenly over the experiment's frames. Empty when either side
// has no frames.
std::vector<ImagePair> pairImages(const ImageSequence& experiment, const ImageSequence& simulation,
                                  const std::vector<double>& times, size_t max_pairs = 4);

}  // namespace graintwin::compare
