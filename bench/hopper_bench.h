// bench case hopper20k: the bundled flat-bottomed hopper (datasets/rigs/hopper-40mm.toml with
// datasets/materials/washed-coal-dry.toml and the seed's hopper set mu_r = 0.05: ~20,000
// spheres) from the first poured particle to the end of the discharge, timed as a whole (fill,
// gate, discharge, measurement).
#pragma once

#include <ostream>

#include "bench_cases.h"

namespace graintwin::bench {

// One line per thread count.
void runHopperBench(const BenchOptions& options, std::ostream& out);

}  // namespace graintwin::bench
