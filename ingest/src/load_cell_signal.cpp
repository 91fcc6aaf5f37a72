#include "graintwin/ingest/load_cell_signal.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "graintwin/core/error.h"
#include "number_text.h"

namespace graintwin::ingest {

namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

[[noreturn]] void refuseNonFinite(const LoadCellTable& table, const ForceConversion& c, size_t i) {
  const int line = i < table.line.size() ? table.line[i] : 0;
  GT_INPUT_ERROR((InputLocation{table.source, line, table.reading_column,
                                printableText(table.reading_header)}),
                 "the reading " + number(table.reading[i]) + " " + table.reading_unit.symbol +
                     " converts to a force of " + number(c.scale * (table.reading[i] - c.offset)) +
                     " N, which is not a finite double; expected a reading whose force is finite "
                     "(" +
                     c.description + ")");
}

}  // namespace

ForceConversion forceConversion(const LoadCellTable& table, const LoadCellInfo& lc,
                                const std::string& manifest_source) {
  const ReadingUnit& unit = table.reading_unit;
  const InputLocation at{manifest_source, 0, 0, "load_cell.calibration_factor"};
  ForceConversion c;
  c.offset = lc.calibration_offset;
  std::string formula;
  if (lc.calibration_unit.empty()) {
    if (unit.quantity == Quantity::voltage || unit.quantity == Quantity::counts)
      GT_INPUT_ERROR(at, "the reading is in " + unit.symbol +
                             "; give load_cell.calibration_factor with load_cell.calibration_unit "
                             "(e.g. 'N/" +
                             unit.symbol + "') to turn it into a force");
    // A dimensionless gain on a force or mass reading.
    const double gravity = unit.quantity == Quantity::mass ? lc.gravity : 1.0;
    c.scale = lc.calibration_factor * unit.to_si * gravity;
    formula =
        number(lc.calibration_factor) + " * " + number(unit.to_si) +
        (unit.quantity == Quantity::mass ? " kg/" + unit.symbol + " * " + number(gravity) + " m/s^2"
                                         : " N/" + unit.symbol);
  } else {
    const auto slash = lc.calibration_unit.find('/');
    const auto out = findReadingUnit(lc.calibration_unit.substr(0, slash));
    const auto in = findReadingUnit(lc.calibration_unit.substr(slash + 1));
    GT_ASSERT(out && in);  // checked by the manifest reader
    if (in->quantity != unit.quantity)
      GT_INPUT_ERROR((InputLocation{manifest_source, 0, 0, "load_cell.calibration_unit"}),
                     "the calibration is per " + in->symbol + " (" + quantityName(in->quantity) +
                         ") but the reading is in " + unit.symbol + " (" +
                         quantityName(unit.quantity) + ")");
    const double gravity = out->quantity == Quantity::mass ? lc.gravity : 1.0;
    // factor [out/in] -> SI out per SI in, times the reading's SI per unit.
    c.scale = lc.calibration_factor * out->to_si / in->to_si * unit.to_si * gravity;
    formula = number(lc.calibration_factor) + " " + lc.calibration_unit + " * " +
              number(out->to_si / in->to_si * unit.to_si) + " (" + out->symbol + " SI per " +
              unit.symbol + ")" + (gravity != 1.0 ? " * " + number(gravity) + " m/s^2" : "");
  }
  if (!std::isfinite(c.scale) || c.scale == 0)
    GT_INPUT_ERROR(at, "the calibration gives " + number(c.scale) +
                           " N per reading unit, which is not a finite nonzero double; expected "
                           "a " +
                           (c.scale == 0 ? "larger" : "smaller") + " calibration_factor");
  c.description =
      "force_N = " + formula + " * (reading_" + unit.symbol + " - " + number(c.offset) + ")";
  return c;
}

TimeSeries convertToForce(const LoadCellTable& table, const ForceConversion& c) {
  TimeSeries force{"platform_force", "N", table.time, std::vector<double>(table.reading.size())};
  for (size_t i = 0; i < table.reading.size(); ++i) {
    force.value[i] = c.scale * (table.reading[i] - c.offset);
    // A finite reading can still overflow (1e306 kN); inf would turn the tare and noise NaN.
    if (!std::isfinite(force.value[i])) refuseNonFinite(table, c, i);
  }
  return force;
}

}  // namespace graintwin::ingest
