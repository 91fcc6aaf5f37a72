#include "number_text.h"

#include <charconv>
#include <cmath>
#include <cstdio>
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

namespace {

// Length of the valid UTF-8 sequence of two to four bytes starting at text[i], or 0.
size_t utf8Length(std::string_view text, size_t i) {
  const auto lead = static_cast<unsigned char>(text[i]);
  const size_t n = lead >= 0xC2 && lead <= 0xDF   ? 2
                   : lead >= 0xE0 && lead <= 0xEF ? 3
                   : lead >= 0xF0 && lead <= 0xF4 ? 4
                                                  : 0;
  if (n == 0 || i + n > text.size()) return 0;
  for (size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) return 0;
  return n;
}

}  // namespace

std::string printableText(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7F) {
      out += text[i++];
    } else if (const size_t n = c >= 0x80 ? utf8Length(text, i) : 0; n > 0) {
      out.append(text.substr(i, n));
      i += n;
    } else {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
      ++i;
    }
  }
  return out;
}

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
  if (end != last) return CellNumber::invalid;
  // from_chars reports overflow and underflow (1e400, 1e-400) alike; both are refused.
  if (error == std::errc::result_out_of_range) return CellNumber::out_of_range;
  if (error != std::errc()) return CellNumber::invalid;
  if (!std::isfinite(value)) return CellNumber::missing;
  return CellNumber::ok;
}

}  // namespace graintwin::ingest
