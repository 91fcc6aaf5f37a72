#include "graintwin/ingest/csv_dialect.h"

#include <array>
#include <vector>

#include "graintwin/core/error.h"
#include "number_text.h"

namespace graintwin::ingest {

namespace {

constexpr size_t kSniffLines = 50;

// The first records (lines, joined across quoted newlines) that are neither blank nor comments;
// a partial last record is left out unless it is the only one.
std::vector<std::string_view> sniffLines(std::string_view head, char comment) {
  std::vector<std::string_view> lines;
  size_t start = 0;
  if (head.substr(0, 3) == "\xEF\xBB\xBF") start = 3;  // UTF-8 byte order mark
  bool quoted = false;
  size_t i = start;
  for (; i < head.size() && lines.size() < kSniffLines; ++i) {
    if (head[i] == '"') quoted = !quoted;
    if (head[i] != '\n' || quoted) continue;
    const std::string_view line = trimBlanks(head.substr(start, i - start));
    start = i + 1;
    if (line.empty() || (comment != 0 && line.front() == comment)) continue;
    lines.push_back(line);
  }
  if (lines.empty() && start < head.size()) {
    const std::string_view line = trimBlanks(head.substr(start));
    if (!line.empty() && !(comment != 0 && line.front() == comment)) lines.push_back(line);
  }
  return lines;
}

size_t countOutsideQuotes(std::string_view line, char c) {
  size_t count = 0;
  bool quoted = false;
  for (char ch : line) {
    if (ch == '"')
      quoted = !quoted;
    else if (ch == c && !quoted)
      ++count;
  }
  return count;
}

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

// True when the line holds a "digits,digits" number outside or (for comma delimiters) inside
// quotes, i.e. a decimal comma.
bool hasDecimalComma(std::string_view line, char delimiter) {
  bool quoted = false;
  for (size_t i = 1; i + 1 < line.size(); ++i) {
    if (line[i - 1] == '"') quoted = !quoted;
    if (line[i] != ',' || !isDigit(line[i - 1]) || !isDigit(line[i + 1])) continue;
    if (delimiter != ',' || quoted) return true;
  }
  return false;
}

}  // namespace

std::string delimiterName(char delimiter) {
  switch (delimiter) {
    case ',':
      return "comma";
    case ';':
      return "semicolon";
    case '\t':
      return "tab";
    default:
      return std::string("'") + delimiter + "'";
  }
}

CsvDialect detectCsvDialect(std::string_view head, const CsvDialect& given,
                            const std::string& source) {
  CsvDialect out = given;
  const auto lines = sniffLines(head, given.comment);
  if (out.delimiter == 0) {
    // Prefer tab and semicolon: a comma may be a decimal mark when they delimit.
    constexpr std::array<char, 3> candidates = {'\t', ';', ','};
    // A delimiter qualifies when the first record has it and at least half the records have
    // it as often (a malformed row is the reader's to report, not a reason to guess again).
    for (char c : candidates) {
      if (lines.empty()) break;
      const size_t first = countOutsideQuotes(lines.front(), c);
      if (first == 0) continue;
      size_t agree = 0;
      for (auto line : lines) agree += countOutsideQuotes(line, c) == first;
      if (2 * agree >= lines.size()) {
        out.delimiter = c;
        break;
      }
    }
    if (out.delimiter == 0) {
      if (lines.empty()) {
        out.delimiter = ',';  // nothing to read; the reader reports the empty file
      } else {
        GT_INPUT_ERROR((InputLocation{source, 0, 0, ""}),
                       "cannot tell the column delimiter: expected the same number of commas, "
                       "semicolons or tabs on each of the first lines (at least 2 columns); set "
                       "load_cell.delimiter in the manifest");
      }
    }
  }
  if (out.decimal == 0) {
    out.decimal = '.';
    for (auto line : lines)
      if (hasDecimalComma(line, out.delimiter)) {
        out.decimal = ',';
        break;
      }
  }
  return out;
}

}  // namespace graintwin::ingest
