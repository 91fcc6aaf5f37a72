// How a logger wrote its CSV: delimiter, decimal mark, header, comment lines. Anything left
// unset is detected from the first lines of the file.
#pragma once

#include <string>
#include <string_view>

namespace graintwin::ingest {

enum class HeaderMode { detect, present, absent };

struct CsvDialect {
  char delimiter = 0;  // ',', ';' or '\t'; 0 = detect
  char decimal = 0;    // '.' or ','; 0 = detect (',' only when the delimiter is not ',' or the
                       // field is quoted)
  HeaderMode header = HeaderMode::detect;
  char comment = '#';  // lines whose first non-blank character is this are skipped; 0 = none
};

// Fills in the unset parts of `given` from `head` (the start of the file, whole lines).
// Throws InputError naming `source` when the delimiter cannot be told.
CsvDialect detectCsvDialect(std::string_view head, const CsvDialect& given,
                            const std::string& source);

// "comma", "semicolon", "tab" for messages.
std::string delimiterName(char delimiter);

}  // namespace graintwin::ingest
