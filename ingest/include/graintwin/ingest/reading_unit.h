// Units of the columns a load-cell logger writes, read from a header ("Force (N)", "mass [kg]",
// "g", "Time (ms)") or named in the manifest. Conversion to SI happens here and nowhere else.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace graintwin::ingest {

// What a column measures.
enum class Quantity {
  time,       // converts to s
  timestamp,  // ISO-8601 date-time text; converts to s after the first sample
  force,      // converts to N
  mass,       // converts to kg (then to N with the local gravity)
  voltage,    // a bridge output; needs a calibration factor to become a force or a mass
  counts,     // raw ADC counts; needs a calibration factor
};

std::string quantityName(Quantity quantity);

struct ReadingUnit {
  std::string symbol;  // canonical symbol as written in the record, e.g. "ms", "lbf", "mV"
  Quantity quantity = Quantity::force;
  double to_si = 1.0;  // SI value per unit: s, N, kg or V per unit; 1 for counts/timestamps
};

// The unit named by `symbol` (case-sensitive for SI prefixes; "us", "µs" and "μs" are all
// microseconds), or nullopt when unknown.
std::optional<ReadingUnit> findReadingUnit(std::string_view symbol);
// The symbols findReadingUnit() knows, for error messages.
std::string knownUnitSymbols();

// A header cell split into its name and unit: "Force (N)" -> {"Force", "N"},
// "mass [kg]" -> {"mass", "kg"}, "Time/s" -> {"Time", "s"}; a cell that is itself a known
// unit symbol ("g", "kN") gives {"", symbol}; a cell without a unit gives {cell, ""}.
struct HeaderCell {
  std::string name;  // column name without the unit, trimmed
  std::string unit;  // unit symbol as written, trimmed; empty when the header states none
};
HeaderCell splitHeaderCell(std::string_view cell);

}  // namespace graintwin::ingest
