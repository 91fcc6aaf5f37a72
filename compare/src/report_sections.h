// Private: the sections of the HTML report, each a self-contained HTML fragment.
#pragma once

#include <string>
#include <vector>

#include "graintwin/compare/comparison.h"

namespace graintwin::compare::detail {

std::string metricsSection(const std::string& title, const std::string& id,
                           const std::vector<Metric>& metrics);
std::string plotsSection(const Comparison& c);
// `drum`: the time-averaged drum images (photo, rendering; overlay, difference), captioned.
std::string imagesSection(const std::vector<ImagePair>& pairs, bool drum = false);
std::string alignmentSection(const Comparison& c);
std::string tolerancesSection(const Tolerances& t);
std::string provenanceSection(const Comparison& c);
std::string warningsSection(const std::vector<std::string>& warnings);

// "%.4g" of a number; "-" for a missing or non-finite one.
std::string number(double v);
// A PNG as a data URI: the bytes given, or the file read now (InputError naming it when it
// cannot be read or is not a PNG).
std::string pngDataUri(const ImageFrame& frame);

}  // namespace graintwin::compare::detail
