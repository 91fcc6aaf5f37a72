// Wall force time series as CSV: OUTDIR/walls.csv, one row per recorded time,
//   time_s,<wall>_fx_N,<wall>_fy_N,<wall>_fz_N,<wall>_tx_Nm,<wall>_ty_Nm,<wall>_tz_Nm,...
// for every wall in definition order. Numbers are written shortest-round-trip (they read back
// to the same doubles). Written atomically.
#pragma once

#include <string>
#include <vector>

#include "graintwin/sim/simulation.h"

namespace graintwin::sim {

// The header line (without newline) for these walls.
std::string wallsCsvHeader(const std::vector<WallForceHistory>& walls);
// The whole CSV text. All histories must share their time samples (the engine records every
// wall at the same times); throws graintwin::Error otherwise.
std::string wallsCsv(const std::vector<WallForceHistory>& walls);
void writeWallsCsv(const std::string& path, const std::vector<WallForceHistory>& walls);

}  // namespace graintwin::sim
