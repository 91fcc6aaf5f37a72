#include "graintwin/compare/image_pairing.h"

#include <cmath>

namespace graintwin::compare {
namespace {

size_t nearestFrame(const std::vector<double>& times, double t) {
  size_t best = 0;
  for (size_t i = 1; i < times.size(); ++i)
    if (std::abs(times[i] - t) < std::abs(times[best] - t)) best = i;
  return best;
}

ImageFrame relative(const ImageFrame& f, double time_after_release) {
  ImageFrame out = f;
  out.time = time_after_release;
  return out;
}

}  // namespace

std::vector<double> timesAfterRelease(const ImageSequence& s) {
  const double t0 = s.release_time.value_or(0.0);
  std::vector<double> t;
  t.reserve(s.frames.size());
  for (const ImageFrame& f : s.frames) t.push_back(f.time - t0);
  return t;
}

std::vector<ImagePair> pairImages(const ImageSequence& experiment, const ImageSequence& simulation,
                                  const std::vector<double>& times, size_t max_pairs) {
  std::vector<ImagePair> pairs;
  if (experiment.frames.empty() || simulation.frames.empty()) return pairs;
  const std::vector<double> te = timesAfterRelease(experiment);
  const std::vector<double> ts = timesAfterRelease(simulation);
  std::vector<double> wanted = times;
  if (wanted.empty()) {
    const size_t n = std::min(max_pairs, te.size());
    for (size_t k = 0; k < n; ++k)  // evenly over the frames, first and last included
      wanted.push_back(te[n == 1 ? 0 : k * (te.size() - 1) / (n - 1)]);
  }
  for (double t : wanted) {
    const size_t ie = nearestFrame(te, t), is = nearestFrame(ts, t);
    pairs.push_back({t, relative(experiment.frames[ie], te[ie]),
                     relative(simulation.frames[is], ts[is]), std::abs(te[ie] - ts[is])});
  }
  return pairs;
}

}  // namespace graintwin::compare
