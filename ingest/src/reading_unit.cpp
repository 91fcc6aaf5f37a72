#include "graintwin/ingest/reading_unit.h"

#include <array>

#include "graintwin/core/units.h"

namespace graintwin::ingest {

namespace {

struct UnitEntry {
  const char* symbol;     // as it may appear in a header
  const char* canonical;  // as written in the record
  Quantity quantity;
  double to_si;
};

constexpr double kPound = 0.45359237;  // kg per pound (exact by definition)

const std::array<UnitEntry, 24> kUnits = {{
    {"s", "s", Quantity::time, units::s},
    {"ms", "ms", Quantity::time, units::ms},
    {"us", "us", Quantity::time, units::us},
    {"\xC2\xB5s", "us", Quantity::time, units::us},  // micro sign
    {"\xCE\xBCs", "us", Quantity::time, units::us},  // Greek mu
    {"ns", "ns", Quantity::time, 1e-9},
    {"iso8601", "iso8601", Quantity::timestamp, 1.0},
    {"N", "N", Quantity::force, units::N},
    {"mN", "mN", Quantity::force, 1e-3},
    {"kN", "kN", Quantity::force, units::kN},
    {"lbf", "lbf", Quantity::force, units::lbf},
    {"kgf", "kgf", Quantity::force, units::standard_gravity},
    {"kg", "kg", Quantity::mass, units::kg},
    {"g", "g", Quantity::mass, units::g},
    {"lb", "lb", Quantity::mass, kPound},
    {"V", "V", Quantity::voltage, 1.0},
    {"mV", "mV", Quantity::voltage, 1e-3},
    {"uV", "uV", Quantity::voltage, 1e-6},
    {"\xC2\xB5V", "uV", Quantity::voltage, 1e-6},
    {"\xCE\xBCV", "uV", Quantity::voltage, 1e-6},
    {"counts", "counts", Quantity::counts, 1.0},
    {"count", "counts", Quantity::counts, 1.0},
    {"adc", "counts", Quantity::counts, 1.0},
    {"raw", "counts", Quantity::counts, 1.0},
}};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

}  // namespace

std::string quantityName(Quantity quantity) {
  switch (quantity) {
    case Quantity::time:
      return "time";
    case Quantity::timestamp:
      return "timestamp";
    case Quantity::force:
      return "force";
    case Quantity::mass:
      return "mass";
    case Quantity::voltage:
      return "voltage";
    case Quantity::counts:
      return "counts";
  }
  return "unknown";
}

std::optional<ReadingUnit> findReadingUnit(std::string_view symbol) {
  symbol = trim(symbol);
  for (const auto& u : kUnits)
    if (symbol == u.symbol) return ReadingUnit{u.canonical, u.quantity, u.to_si};
  return std::nullopt;
}

std::string knownUnitSymbols() {
  return "time: s, ms, us, ns, iso8601; force: N, mN, kN, lbf, kgf; mass: kg, g, lb; "
         "voltage (with a calibration): V, mV, uV; ADC counts (with a calibration): counts";
}

HeaderCell splitHeaderCell(std::string_view cell) {
  cell = trim(cell);
  if (cell.size() >= 2) {
    const char close = cell.back();
    const char open = close == ')' ? '(' : close == ']' ? '[' : '\0';
    if (open != '\0') {
      const size_t at = cell.rfind(open);
      if (at != std::string_view::npos)
        return {std::string(trim(cell.substr(0, at))),
                std::string(trim(cell.substr(at + 1, cell.size() - at - 2)))};
    }
  }
  const size_t slash = cell.rfind('/');
  if (slash != std::string_view::npos && slash + 1 < cell.size() &&
      findReadingUnit(cell.substr(slash + 1)))
    return {std::string(trim(cell.substr(0, slash))), std::string(trim(cell.substr(slash + 1)))};
  if (findReadingUnit(cell)) return {"", std::string(cell)};
  return {std::string(cell), ""};
}

}  // namespace graintwin::ingest
