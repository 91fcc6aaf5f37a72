// Streaming reader of load-cell CSV files (libcsv): one time column and one reading column,
// units from the header or the manifest, defects refused or repaired per the RepairPolicy.
// Memory is bounded by the output arrays: the file is read in blocks and never held whole.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "graintwin/ingest/csv_dialect.h"
#include "graintwin/ingest/reading_unit.h"
#include "graintwin/ingest/repair.h"

namespace graintwin::ingest {

// A column chosen by header name (full cell text, or the name without its unit, compared
// without regard to case) or by 1-based position.
struct ColumnSelector {
  std::string name;  // header name; empty = use `index`
  int index = 0;     // 1-based column number, used when `name` is empty
};

struct LoadCellCsvOptions {
  CsvDialect dialect;                    // unset parts are detected
  ColumnSelector time_column{"", 1};     // default: the first column
  ColumnSelector reading_column{"", 2};  // default: the second column
  std::string time_unit;                 // unit symbol of the time column; empty = from the header
  std::string reading_unit;         // unit symbol of the reading column; empty = from the header
  RepairPolicy repair;              // what to do with defects (default: refuse them all)
  size_t max_listed_repairs = 200;  // repairs listed one by one; the rest are counted
};

// The time and reading columns of a load-cell file, raw (as written) and clean (repaired,
// strictly increasing time).
struct LoadCellTable {
  std::string source;               // file name as given, for messages
  CsvDialect dialect;               // the dialect used (detected parts filled in)
  bool has_header = false;          // whether the first row was a header
  std::vector<std::string> header;  // header cells as written (empty without a header)
  int column_count = 0;             // fields per row
  int time_column = 0;              // 1-based column number of the time
  int reading_column = 0;           // 1-based column number of the reading
  std::string time_header;          // header cell of the time column ("" without a header)
  std::string reading_header;       // header cell of the reading column
  ReadingUnit time_unit;            // unit of time_raw (quantity time or timestamp)
  ReadingUnit reading_unit;         // unit of reading_raw and reading

  // Raw: one entry per data row in file order, the numbers exactly as written (NaN where a
  // cell was missing or unreadable and a repair was allowed).
  std::vector<double> time_raw;            // in time_unit; empty for timestamp columns
  std::vector<std::int64_t> timestamp_ns;  // ns since 1970 UTC for timestamp columns, else empty;
                                           // INT64_MIN where missing
  std::vector<double> reading_raw;         // in reading_unit

  // Clean: after repairs; time strictly increasing, no NaN.
  std::vector<double> time;     // s on the logger's clock (timestamps: s after the first sample)
  std::vector<double> reading;  // in reading_unit
  // Line of each clean row in the file (an average: its first), for error messages. 32-bit:
  // the reader has no limit on lines (it streams), but the messages' InputLocation::line is an
  // int, so a line beyond INT32_MAX is stored as INT32_MAX, as every message of the reader
  // shows it; 64 bits would cost 4 more bytes a row for nothing.
  std::vector<std::int32_t> line;
  std::int64_t timestamp_origin_ns = 0;  // ns since 1970 UTC of time = 0 for timestamp columns

  RepairLog repairs;            // every repair made
  long long lines = 0;          // physical lines in the file
  long long comment_lines = 0;  // lines skipped as comments
  std::uint64_t bytes = 0;      // size of the input
};

// Reads `path`. Throws InputError naming file, line, column and the header cell for bad input.
LoadCellTable readLoadCellCsv(const std::string& path, const LoadCellCsvOptions& options = {});
// Reads CSV text; `source` stands in for the file name in errors.
LoadCellTable readLoadCellCsvText(std::string_view text, const std::string& source,
                                  const LoadCellCsvOptions& options = {});

}  // namespace graintwin::ingest
