// Parsing the numbers of a CSV cell (private to ingest).
#pragma once

#include <string>
#include <string_view>

namespace graintwin::ingest {

enum class CellNumber {
  ok,            // a finite number
  missing,       // empty, NaN, NA, N/A, null, '-', or not finite (inf)
  out_of_range,  // a well-formed number whose magnitude a double cannot hold (1e400, 1e-400)
  invalid,       // anything else
};

// Parses a decimal number with `decimal` ('.' or ',') as the decimal mark; surrounding blanks
// are ignored; a leading '+' is allowed; exponents are allowed.
CellNumber parseCellNumber(std::string_view cell, char decimal, double& value);

std::string_view trimBlanks(std::string_view s);

// `text` as it can be shown in a message: printable ASCII and valid UTF-8 as they are, every
// other byte (control characters, NUL, stray bytes of another encoding) as \xNN.
std::string printableText(std::string_view text);

}  // namespace graintwin::ingest
