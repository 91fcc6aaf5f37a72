// Parsing the numbers of a CSV cell (private to ingest).
#pragma once

#include <string_view>

namespace graintwin::ingest {

enum class CellNumber {
  ok,       // a finite number
  missing,  // empty, NaN, NA, N/A, null, '-', or not finite (inf)
  invalid,  // anything else
};

// Parses a decimal number with `decimal` ('.' or ',') as the decimal mark; surrounding blanks
// are ignored; a leading '+' is allowed; exponents are allowed.
CellNumber parseCellNumber(std::string_view cell, char decimal, double& value);

std::string_view trimBlanks(std::string_view s);

}  // namespace graintwin::ingest
