// bench cases slump60 and slump60clumps: the bundled 60 mm swing-arm slump
// (datasets/rigs/slump-60mm.toml with datasets/materials/washed-coal-dry.toml, size scale 3.55
// for ~5,000 spheres, or as many two-sphere clumps of the material's "pair" shape) from the
// first poured particle to the pile at rest, timed as a whole (fill, release, slump).
#pragma once

#include <ostream>

#include "bench_cases.h"

namespace graintwin::bench {

// One line per thread count; the particle count includes the frozen base.
void runSlumpBench(const BenchOptions& options, std::ostream& out);
// The same with clumps; the particle count is of member spheres (with the base's spheres).
void runSlumpClumpBench(const BenchOptions& options, std::ostream& out);

}  // namespace graintwin::bench
