// libFuzzer target: the load-cell CSV reader (and the discharge analysis behind it) on arbitrary
// bytes. The first byte picks dialect and repair options; bad input may only raise InputError.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "graintwin/core/discharge_analysis.h"
#include "graintwin/core/error.h"
#include "graintwin/ingest/load_cell_csv.h"

using namespace graintwin;
using namespace graintwin::ingest;
using namespace graintwin::signals;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const std::uint8_t choice = data[0];
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  LoadCellCsvOptions options;
  const char delimiters[] = {0, ',', ';', '\t'};
  options.dialect.delimiter = delimiters[choice & 3];
  options.dialect.decimal = (choice & 4) ? ',' : 0;
  options.dialect.header = (choice & 8) ? HeaderMode::present : HeaderMode::detect;
  if (choice & 16) {
    options.repair.missing_value = MissingValueRepair::interpolate;
    options.repair.duplicate_time = DuplicateTimeRepair::average;
    options.repair.backward_time = BackwardTimeRepair::sort;
    options.repair.malformed_row = MalformedRowRepair::drop;
  } else if (choice & 32) {
    options.repair.missing_value = MissingValueRepair::drop;
    options.repair.duplicate_time = DuplicateTimeRepair::drop;
    options.repair.backward_time = BackwardTimeRepair::drop;
  }
  if (choice & 64) {
    options.time_unit = "ms";
    options.reading_unit = "N";
  }
  options.max_listed_repairs = 8;
  try {
    const LoadCellTable table = readLoadCellCsvText(text, "fuzz.csv", options);
    if (table.time.size() != table.reading.size()) __builtin_trap();
    for (size_t i = 1; i < table.time.size(); ++i)
      if (!(table.time[i] > table.time[i - 1])) __builtin_trap();  // clean time must increase
    if (choice & 128) {
      TimeSeries force{"f", "N", table.time, table.reading};
      DischargeSettings settings;
      settings.drop_height = 0.2;
      analyseDischarge(force, settings);
    }
  } catch (const InputError&) {
    // refused with a located message: the expected outcome for bad input
  }
  return 0;
}
