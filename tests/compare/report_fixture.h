// A complete comparison for the report tests: a slump-like pile and a hopper discharge on both
// sides (the experiment noisy, its clock shifted), image pairs, a rendered simulation side and
// provenance text that needs escaping.
#pragma once

#include <cstdint>
#include <string>

#include "graintwin/compare/comparison.h"

namespace graintwin::compare::test {

// The text put in the experiment's source: escaping must neutralise it.
inline constexpr const char* kHostileText = "<script>alert(\"x\")</script> & 'q' <b>";

// An 8-bit RGB PNG (stored deflate blocks, no compression) of a sand-coloured triangle "pile"
// of height `pile_rows` on a grey backdrop.
std::string trianglePng(int width, int height, int pile_rows);

Comparison sampleComparison();

// The same experiment against three simulation replicates (flanks 30.5 to 33.5 deg, piles 47
// to 53 mm, flow rates 0.47 to 0.53 kg/s): metrics with their spread, profile and force bands.
Comparison sampleReplicateComparison();

}  // namespace graintwin::compare::test
