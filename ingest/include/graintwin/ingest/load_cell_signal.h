// From the load-cell reading as logged to the platform force in SI: calibration (factor and
// offset) for bridge voltages and ADC counts, unit conversion, and mass -> force with the local
// gravity. The conversion is stated in words for the record.
#pragma once

#include <string>

#include "graintwin/core/time_series.h"
#include "graintwin/ingest/load_cell_csv.h"
#include "graintwin/ingest/manifest.h"

namespace graintwin::ingest {

struct ForceConversion {
  double scale = 1;         // N per reading unit: force = scale * (reading - offset)
  double offset = 0;        // reading unit, subtracted first
  std::string description;  // e.g. "force_N = 9.80665 * 0.001 * (reading_g - 0)"
};

// The conversion for `table`'s reading unit under the manifest's calibration. Throws
// InputError at the manifest's keys when a voltage or count reading has no calibration, or the
// calibration's input unit is not the reading's kind, or the scale is not a finite double.
ForceConversion forceConversion(const LoadCellTable& table, const LoadCellInfo& load_cell,
                                const std::string& manifest_source);

// The clean signal as force (N) on the logger's clock (s). Throws InputError naming the CSV
// line of the first reading whose force is not a finite double.
TimeSeries convertToForce(const LoadCellTable& table, const ForceConversion& conversion);

}  // namespace graintwin::ingest
