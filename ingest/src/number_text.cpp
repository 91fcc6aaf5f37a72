#include "number_text.h"

#include <charconv>
#include <cmath>
#include <cstring>

namespace graintwin::ingest {

std::string_view trimBlanks(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

namespace {

bool isMissingToken(std::string_view s) {
  static constexpr std::string_view tokens[] = {"nan", "NaN", "NAN",  "-nan", "+nan", "NA",
                                                "N/A", "n/a", "null", "NULL", "-"};
  for (auto t : tokens)
    if (s == t) return true;
  return false;
}

}  // namespace

CellNumber parseCellNumber(std::string_view cell, char decimal, double& value) {
  cell = trimBlanks(cell);
  if (cell.empty() || isMissingToken(cell)) return CellNumber::missing;
  if (cell.front() == '+') {
    cell.remove_prefix(1);
    if (cell.empty() || cell.front() == '-' || cell.front() == '+') return CellNumber::invalid;
  }
  const char* first = cell.data();
  const char* last = cell.data() + cell.size();
  char buffer[64];
  if (decimal == ',') {
    if (cell.size() >= sizeof(buffer) || std::memchr(first, '.', cell.size()))
      return CellNumber::invalid;
    for (size_t i = 0; i < cell.size(); ++i) buffer[i] = cell[i] == ',' ? '.' : cell[i];
    first = buffer;
    last = buffer + cell.size();
  }
  const auto [end, error] = std::from_chars(first, last, value, std::chars_format::general);
  if (error != std::errc() || end != last) return CellNumber::invalid;
  if (!std::isfinite(value)) return CellNumber::missing;
  return CellNumber::ok;
}

}  // namespace graintwin::ingest
