#include "graintwin/ingest/load_cell_csv.h"

#include <csv.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <numeric>
#include <sstream>

#include "graintwin/core/error.h"
#include "graintwin/ingest/iso8601.h"
#include "number_text.h"

namespace graintwin::ingest {

namespace {

constexpr size_t kBlockBytes = 4 << 20;   // read size
constexpr size_t kSniffBytes = 64 << 10;  // head used to detect the dialect

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// A cell as a message shows it: at most 40 bytes, non-printable bytes escaped (\x00), so that a
// NUL neither cuts the message nor a control character garbles the terminal.
std::string quoteCell(std::string_view cell) {
  std::string shown = printableText(cell.substr(0, 40));
  if (cell.size() > 40) shown += "...";
  return "'" + shown + "'";
}

// What the reader says about a number it cannot take from a cell.
std::string numberProblem(CellNumber status, char decimal, const std::string& cell) {
  if (status == CellNumber::out_of_range)
    return "the number " + quoteCell(cell) +
           " is out of range for a double (nonzero magnitudes from about 4.9e-324 to 1.8e308)";
  return "expected a number (decimal mark '" + std::string(1, decimal) + "'), found " +
         quoteCell(cell);
}

// Whether a cell's text must be kept for the error message about its number.
bool keepsText(CellNumber status) {
  return status == CellNumber::invalid || status == CellNumber::out_of_range;
}

std::string formatSeconds(double t) {
  std::ostringstream s;
  s.precision(9);
  s << t << " s";
  return s.str();
}

// Feeds lines to libcsv, skipping comment lines, and turns rows into the table.
class CsvStream {
 public:
  CsvStream(std::string source, const LoadCellCsvOptions& options)
      : options_(options), policy_(options.repair) {
    table_.source = std::move(source);
    table_.repairs = RepairLog(options.max_listed_repairs);
    if (csv_init(&parser_, CSV_REPALL_NL) != 0) throw Error("csv_init failed", GT_CODE_LOCATION);
    parser_initialised_ = true;
  }
  ~CsvStream() {
    if (parser_initialised_) csv_free(&parser_);
  }
  CsvStream(const CsvStream&) = delete;
  CsvStream& operator=(const CsvStream&) = delete;

  // The first block decides the dialect; call before the first feed().
  void start(std::string_view head) {
    refuseUtf16(head);
    table_.dialect = detectCsvDialect(head, options_.dialect, table_.source);
    csv_set_delim(&parser_, static_cast<unsigned char>(table_.dialect.delimiter));
    if (table_.dialect.delimiter == '\t') csv_set_space_func(&parser_, isSpaceNotTab);
    if (head.substr(0, 3) == "\xEF\xBB\xBF") skip_bytes_ = 3;
  }

  // Reserves the output arrays for a file of `total_bytes` whose head is `head`, so that they
  // grow once rather than by doubling (memory is still bounded by the output arrays).
  void reserveFor(std::string_view head, std::uint64_t total_bytes) {
    const size_t newlines = static_cast<size_t>(std::count(head.begin(), head.end(), '\n'));
    if (newlines < 2 || total_bytes <= head.size()) return;
    const double bytes_per_line = static_cast<double>(head.size()) / static_cast<double>(newlines);
    const auto rows =
        static_cast<size_t>(1.02 * static_cast<double>(total_bytes) / bytes_per_line) + 16;
    for (auto* v : {&table_.time_raw, &table_.reading_raw, &table_.time, &table_.reading})
      v->reserve(rows);
    table_.line.reserve(rows);
  }

  void feed(const char* data, size_t size) {
    table_.bytes += size;
    if (skip_bytes_ > 0) {
      const size_t skip = std::min(skip_bytes_, size);
      data += skip;
      size -= skip;
      skip_bytes_ -= skip;
    }
    if (size > 0 && csv_parse(&parser_, data, size, onField, onRow, this) != size) libcsvFailed();
  }

  LoadCellTable finish() {
    if (csv_fini(&parser_, onField, onRow, this) != 0) libcsvFailed();
    if (!at_line_start_) ++table_.lines;  // a last line without a newline
    if (!header_decided_ || data_rows_ == 0)
      GT_INPUT_ERROR((InputLocation{table_.source, 0, 0, ""}),
                     table_.has_header ? "the file has a header but no data rows"
                                       : "the file is empty: no data rows");
    if (needs_sort_) sortByTime();
    interpolateMissing();
    if (table_.time.empty())
      GT_INPUT_ERROR((InputLocation{table_.source, 0, 0, ""}),
                     "no usable data rows remain after the repairs");
    return std::move(table_);
  }

 private:
  static int isSpaceNotTab(unsigned char c) { return c == ' '; }

  // libcsv and the dialect detection read bytes; UTF-16 would come out as "no delimiter" or
  // cells full of NULs.
  void refuseUtf16(std::string_view head) const {
    const std::string_view bom = head.substr(0, 2);
    if (bom == "\xFF\xFE" || bom == "\xFE\xFF")
      GT_INPUT_ERROR((InputLocation{table_.source, 1, 1, ""}),
                     std::string("the file is UTF-16 (byte-order mark ") +
                         (bom[0] == '\xFF' ? "FF FE" : "FE FF") +
                         "), which is not supported: expected UTF-8 or ASCII text (convert it, "
                         "e.g. iconv -f UTF-16 -t UTF-8)");
  }

  static void onField(void* field, size_t size, void* self) {
    static_cast<CsvStream*>(self)->field(static_cast<const char*>(field), size);
  }
  static void onRow(int terminator, void* self) {
    static_cast<CsvStream*>(self)->endOfRow(terminator);
  }

  // libcsv reports every unquoted CR and LF (CSV_REPALL_NL), so lines are counted here: a row
  // ends on line lines + 1; newlines inside quoted fields are counted as the fields arrive.
  void endOfRow(int terminator) {
    current_line_ = table_.lines + 1;
    if (field_count_ > 0) {
      if (row_is_comment_) {
        refuseSpanningField();
        ++table_.comment_lines;
        field_count_ = 0;
        if (!header_decided_) first_row_.clear();
      } else {
        row();
      }
    }
    row_is_comment_ = false;
    spans_.clear();
    // A line ends at LF, at CR, or at CR LF (counted once).
    if (terminator == '\r' || (terminator == '\n' && !after_cr_)) {
      ++table_.lines;
      at_line_start_ = true;
    }
    after_cr_ = terminator == '\r';
  }

  [[noreturn]] void libcsvFailed() {
    GT_INPUT_ERROR((InputLocation{table_.source, static_cast<int>(current_line_), 0, ""}),
                   std::string("CSV parser: ") + csv_strerror(csv_error(&parser_)));
  }

  InputLocation where(int column) const {
    std::string key;
    if (table_.has_header && column >= 1 && column <= static_cast<int>(table_.header.size()))
      key = printableText(table_.header[column - 1]);
    return {table_.source, static_cast<int>(std::min<long long>(current_line_, INT_MAX)), column,
            key};
  }

  void field(const char* data, size_t size) {
    ++field_count_;
    at_line_start_ = false;
    after_cr_ = false;
    const std::string_view cell(data, size);
    if (field_count_ == 1) row_line_ = table_.lines + 1;
    // A quoted line end (two memchr scans: find_first_of tests the set at every byte).
    if (std::memchr(data, '\n', size) != nullptr || std::memchr(data, '\r', size) != nullptr) {
      const auto newlines = std::count(cell.begin(), cell.end(), '\n');
      // The last line with some of the field (a quote left open takes the final newline).
      const long long first = table_.lines + 1;
      spans_.push_back({field_count_, first, first + newlines - (cell.back() == '\n' ? 1 : 0)});
      table_.lines += newlines;
    }
    if (field_count_ == 1 && table_.dialect.comment != 0) {
      const std::string_view first = trimBlanks(cell);
      row_is_comment_ = !first.empty() && first.front() == table_.dialect.comment;
    }
    if (row_is_comment_) return;
    if (field_count_ == 1) fast_row_ = units_resolved_;
    if (fast_row_) {  // parse in place; keep the text only for an error message
      if (field_count_ == table_.time_column) {
        if (timestamps_) {
          time_cell_.assign(cell);
        } else {
          time_status_ = parseCellNumber(cell, table_.dialect.decimal, time_number_);
          if (keepsText(time_status_)) time_cell_.assign(cell);
        }
      } else if (field_count_ == table_.reading_column) {
        reading_status_ = parseCellNumber(cell, table_.dialect.decimal, reading_number_);
        if (keepsText(reading_status_)) reading_cell_.assign(cell);
      }
      return;
    }
    if (!header_decided_) first_row_.emplace_back(cell);
    if (field_count_ == table_.time_column) time_cell_.assign(cell);
    if (field_count_ == table_.reading_column) reading_cell_.assign(cell);
  }

  void row() {
    const int fields = field_count_;
    field_count_ = 0;
    if (!header_decided_) {
      decideHeader();
      if (table_.has_header) return;
      resolveColumns();
      time_cell_ = first_row_[table_.time_column - 1];
      reading_cell_ = first_row_[table_.reading_column - 1];
    }
    ++data_rows_;
    refuseSpanningField();
    if (fields != table_.column_count) {
      const int column = fields < table_.column_count ? fields + 1 : table_.column_count + 1;
      malformed(column, "expected " + std::to_string(table_.column_count) +
                            " fields separated by " + delimiterName(table_.dialect.delimiter) +
                            ", found " + std::to_string(fields));
      return;
    }
    if (!units_resolved_) resolveUnits();
    addRow();
  }

  // A data cell with a line end in it is taken for an unbalanced quote: the field ran on over
  // the following lines (to the next quote or to the end of the file), so those rows are lost.
  // Always an error, whatever the malformed-row rule (dropping would drop them silently), and in
  // any column: a text column's quote left open swallows rows as surely as a number's. Quoted
  // line ends are allowed in the header only (docs/manifest.md). Of several such cells in a row,
  // a time or reading cell is named first (a number never spans lines), else the first one.
  void refuseSpanningField() const {
    if (spans_.empty()) return;
    const auto number = std::find_if(spans_.begin(), spans_.end(), [&](const Span& s) {
      return s.column == table_.time_column || s.column == table_.reading_column;
    });
    const Span& span = number != spans_.end() ? *number : spans_.front();
    InputLocation at = where(span.column);
    at.line = static_cast<int>(std::min<long long>(span.line, INT_MAX));
    std::string expected;
    if (row_is_comment_)
      expected = "a comment line may not hold a quoted line end";
    else if (span.column == table_.time_column || span.column == table_.reading_column)
      expected = std::string("expected a number in the ") +
                 (span.column == table_.time_column ? "time" : "reading") + " column";
    else
      expected = "a data cell may not span lines, even in a column that is not read";
    GT_INPUT_ERROR(at, "unbalanced quote: the quoted field opened on line " +
                           std::to_string(span.line) + " runs on to line " +
                           std::to_string(span.end_line) + "; " + expected +
                           " (close the quote or remove it, or remove the line end)");
  }

  // ---- header, columns and units --------------------------------------------------------

  bool cellIsData(std::string_view cell) const {
    double v;
    cell = trimBlanks(cell);
    return cell.empty() ||
           parseCellNumber(cell, table_.dialect.decimal, v) != CellNumber::invalid ||
           parseIso8601Ns(cell).has_value();
  }

  void decideHeader() {
    header_decided_ = true;
    header_line_ = row_line_;  // comment lines may come first
    table_.column_count = static_cast<int>(first_row_.size());
    switch (table_.dialect.header) {
      case HeaderMode::present:
        table_.has_header = true;
        break;
      case HeaderMode::absent:
        table_.has_header = false;
        break;
      case HeaderMode::detect:
        table_.has_header = !std::all_of(first_row_.begin(), first_row_.end(),
                                         [&](const std::string& c) { return cellIsData(c); });
    }
    if (table_.column_count < 2)
      GT_INPUT_ERROR(where(0), "expected at least 2 columns (time and reading) separated by " +
                                   delimiterName(table_.dialect.delimiter) + ", found " +
                                   std::to_string(table_.column_count));
    if (table_.has_header) {
      for (auto& c : first_row_) table_.header.emplace_back(trimBlanks(c));
      resolveColumns();
    }
  }

  int findColumn(const ColumnSelector& selector, const char* what, const char* manifest_key) {
    if (selector.name.empty()) {
      if (selector.index < 1 || selector.index > table_.column_count)
        GT_INPUT_ERROR(where(0), std::string("missing column: the ") + what + " is column " +
                                     std::to_string(selector.index) + " but rows have " +
                                     std::to_string(table_.column_count) + " columns");
      return selector.index;
    }
    if (!table_.has_header)
      GT_INPUT_ERROR(where(0), std::string("missing column: the manifest names the ") + what +
                                   " column '" + selector.name +
                                   "' but the file has no header; give its number instead (" +
                                   manifest_key + " = 2)");
    const std::string wanted = lower(trimBlanks(selector.name));
    for (size_t i = 0; i < table_.header.size(); ++i) {
      const HeaderCell cell = splitHeaderCell(table_.header[i]);
      if (lower(table_.header[i]) == wanted || (!cell.name.empty() && lower(cell.name) == wanted))
        return static_cast<int>(i) + 1;
    }
    std::string list;
    for (const auto& h : table_.header)
      list += (list.empty() ? "'" : ", '") + printableText(h) + "'";
    GT_INPUT_ERROR(where(0), std::string("missing column: no ") + what + " column '" +
                                 selector.name + "' in the header; the header has " + list);
  }

  void resolveColumns() {
    table_.time_column = findColumn(options_.time_column, "time", "load_cell.time_column");
    table_.reading_column =
        findColumn(options_.reading_column, "reading", "load_cell.reading_column");
    if (table_.time_column == table_.reading_column)
      GT_INPUT_ERROR(where(table_.time_column), "the time and reading columns are the same column");
    if (table_.has_header) {
      table_.time_header = table_.header[table_.time_column - 1];
      table_.reading_header = table_.header[table_.reading_column - 1];
    }
  }

  ReadingUnit resolveUnit(int column, const std::string& header, const std::string& manifest_unit,
                          const char* manifest_key, bool is_time) {
    const std::string header_unit = header.empty() ? "" : splitHeaderCell(header).unit;
    InputLocation at = where(column);
    at.line = table_.has_header ? header_line_ : at.line;
    std::optional<ReadingUnit> from_header, from_manifest;
    if (!header_unit.empty()) {
      from_header = findReadingUnit(header_unit);
      if (!from_header)
        GT_INPUT_ERROR(at, "unknown unit '" + printableText(header_unit) + "' in the header cell " +
                               quoteCell(header) + "; known units: " + knownUnitSymbols());
    }
    if (!manifest_unit.empty()) {
      from_manifest = findReadingUnit(manifest_unit);
      if (!from_manifest)
        GT_INPUT_ERROR(at, std::string("unknown unit '") + manifest_unit + "' given as " +
                               manifest_key + "; known units: " + knownUnitSymbols());
      if (from_header && from_header->symbol != from_manifest->symbol)
        GT_INPUT_ERROR(at, "the header says the unit is '" + printableText(header_unit) + "' but " +
                               manifest_key + " says '" + manifest_unit + "'");
    }
    std::optional<ReadingUnit> unit = from_manifest ? from_manifest : from_header;
    if (!unit && is_time && looksLikeIso8601(trimBlanks(time_cell_)))
      unit = findReadingUnit("iso8601");
    if (!unit)
      GT_INPUT_ERROR(at, std::string("unknown unit: the ") + (is_time ? "time" : "reading") +
                             " column states no unit; write it in the header ('Force (N)') or "
                             "give " +
                             manifest_key + "; known units: " + knownUnitSymbols());
    const bool time_quantity =
        unit->quantity == Quantity::time || unit->quantity == Quantity::timestamp;
    if (is_time != time_quantity)
      GT_INPUT_ERROR(at, "unit '" + unit->symbol + "' is a " + quantityName(unit->quantity) +
                             " unit; the " + (is_time ? "time" : "reading") + " column needs " +
                             (is_time ? "a time unit (s, ms, us, ns) or ISO-8601 timestamps"
                                      : "a force, mass, voltage or counts unit"));
    return *unit;
  }

  void resolveUnits() {
    units_resolved_ = true;
    table_.time_unit = resolveUnit(table_.time_column, table_.time_header, options_.time_unit,
                                   "load_cell.time_unit", true);
    table_.reading_unit = resolveUnit(table_.reading_column, table_.reading_header,
                                      options_.reading_unit, "load_cell.reading_unit", false);
    timestamps_ = table_.time_unit.quantity == Quantity::timestamp;
    // Rows dropped before the units were known: now it is known which time array they go to.
    for (; unplaced_raw_ > 0; --unplaced_raw_) pushRaw(std::nan(""), INT64_MIN, std::nan(""));
  }

  // ---- rows ------------------------------------------------------------------------------

  void malformed(int column, const std::string& message) {
    if (policy_.malformed_row == MalformedRowRepair::error)
      GT_INPUT_ERROR(where(column), "malformed row: " + message);
    table_.repairs.add("malformed_row_dropped", current_line_,
                       "column " + std::to_string(column) + ": " + message + "; row dropped");
    if (!units_resolved_) {
      ++unplaced_raw_;  // timestamps or numbers? resolveUnits() files it
      return;
    }
    pushRaw(std::nan(""), INT64_MIN, std::nan(""));
  }

  void pushRaw(double time, std::int64_t stamp, double reading) {
    if (timestamps_)
      table_.timestamp_ns.push_back(stamp);
    else
      table_.time_raw.push_back(time);
    table_.reading_raw.push_back(reading);
  }

  bool missing(int column, const char* what, bool allow_interpolate) {
    const auto rule = policy_.missing_value;
    if (rule == MissingValueRepair::error)
      GT_INPUT_ERROR(where(column), std::string("missing value (NaN or empty) in the ") + what +
                                        " column; expected a number (the manifest may allow "
                                        "repair.missing_value = 'drop' or 'interpolate')");
    if (rule == MissingValueRepair::drop || !allow_interpolate) {
      table_.repairs.add("missing_value_dropped", current_line_,
                         std::string("missing ") + what + "; row dropped");
      return false;
    }
    table_.repairs.add("missing_value_interpolated", current_line_,
                       std::string("missing ") + what + "; interpolated in time");
    return true;
  }

  void addRow() {
    if (!fast_row_) {
      if (!timestamps_)
        time_status_ = parseCellNumber(time_cell_, table_.dialect.decimal, time_number_);
      reading_status_ = parseCellNumber(reading_cell_, table_.dialect.decimal, reading_number_);
    }
    double time_value = time_number_, reading_value = reading_number_;
    std::int64_t stamp = INT64_MIN;
    bool time_ok = true, reading_ok = true;
    if (timestamps_) {
      const std::string_view cell = trimBlanks(time_cell_);
      double unused;
      if (auto ns = parseIso8601Ns(cell)) {
        stamp = *ns;
      } else if (parseCellNumber(cell, table_.dialect.decimal, unused) == CellNumber::missing) {
        time_ok = false;  // the same missing-value cells as in number columns
      } else {
        return malformed(table_.time_column,
                         "expected an ISO-8601 date-time (2026-03-01T12:00:00.000Z), found " +
                             quoteCell(time_cell_));
      }
      time_value = std::nan("");
    } else {
      const CellNumber t = time_status_;
      if (keepsText(t))
        return malformed(table_.time_column, numberProblem(t, table_.dialect.decimal, time_cell_));
      time_ok = t == CellNumber::ok;
      if (!time_ok) time_value = std::nan("");
    }
    const CellNumber r = reading_status_;
    if (keepsText(r))
      return malformed(table_.reading_column,
                       numberProblem(r, table_.dialect.decimal, reading_cell_));
    reading_ok = r == CellNumber::ok;
    if (!reading_ok) reading_value = std::nan("");
    std::int64_t since_origin = 0;
    if (timestamps_ && time_ok && !table_.time.empty() &&
        __builtin_sub_overflow(stamp, table_.timestamp_origin_ns, &since_origin))
      return malformed(table_.time_column,
                       "timestamp " + quoteCell(time_cell_) +
                           " lies more than 292 years from the first one (int64 nanoseconds)");
    pushRaw(time_value, stamp, reading_value);

    if (!time_ok && !missing(table_.time_column, "time", false)) return;
    if (!reading_ok && !missing(table_.reading_column, "reading", true)) return;
    addClean(timestamps_ ? 0.0 : time_value * table_.time_unit.to_si, stamp, reading_value);
  }

  void addClean(double time, std::int64_t stamp, double reading) {
    if (timestamps_) {
      if (table_.time.empty()) table_.timestamp_origin_ns = stamp;
      time = static_cast<double>(stamp - table_.timestamp_origin_ns) * 1e-9;
    }
    if (!table_.time.empty() && !needs_sort_) {
      const double last = table_.time.back();
      if (time == last) {
        switch (policy_.duplicate_time) {
          case DuplicateTimeRepair::error:
            GT_INPUT_ERROR(where(table_.time_column),
                           "duplicated time " + formatSeconds(time) + " (same as line " +
                               std::to_string(last_line_) +
                               "); time must increase (the manifest may allow "
                               "repair.duplicate_time = 'drop' or 'average')");
          case DuplicateTimeRepair::drop:
            table_.repairs.add("duplicate_time_dropped", current_line_,
                               "time " + formatSeconds(time) + " repeats line " +
                                   std::to_string(last_line_) + "; row dropped, first kept");
            return;
          case DuplicateTimeRepair::average:
            table_.repairs.add("duplicate_time_averaged", current_line_,
                               "time " + formatSeconds(time) + " repeats line " +
                                   std::to_string(last_line_) + "; readings averaged");
            averageIntoLast(reading);
            return;
        }
      }
      if (time < last) {
        switch (policy_.backward_time) {
          case BackwardTimeRepair::error:
            GT_INPUT_ERROR(where(table_.time_column),
                           "non-monotonic time: " + formatSeconds(time) + " comes after " +
                               formatSeconds(last) + " at line " + std::to_string(last_line_) +
                               "; time must increase (the manifest may allow "
                               "repair.backward_time = 'drop' or 'sort')");
          case BackwardTimeRepair::drop:
            table_.repairs.add("backward_time_dropped", current_line_,
                               "time " + formatSeconds(time) + " is before " + formatSeconds(last) +
                                   "; row dropped");
            return;
          case BackwardTimeRepair::sort:
            table_.repairs.add("backward_time_sorted", current_line_,
                               "time " + formatSeconds(time) + " is before " + formatSeconds(last) +
                                   "; rows sorted by time");
            needs_sort_ = true;
            break;
        }
      }
    }
    table_.time.push_back(time);
    table_.reading.push_back(reading);
    table_.line.push_back(static_cast<std::int32_t>(std::min<long long>(current_line_, INT32_MAX)));
    duplicates_ = 1;
    last_line_ = current_line_;
  }

  void averageIntoLast(double reading) {
    double& last = table_.reading.back();
    if (std::isnan(last) || std::isnan(reading)) {
      if (std::isnan(last)) last = reading;
      return;
    }
    last += (reading - last) / static_cast<double>(++duplicates_);
  }

  // After a 'sort' repair: stable sort, then the duplicate rule applies to equal times.
  void sortByTime() {
    auto& t = table_.time;
    auto& v = table_.reading;
    auto& line = table_.line;
    std::vector<size_t> order(t.size());
    std::iota(order.begin(), order.end(), size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return t[a] < t[b]; });
    std::vector<double> ts, vs;
    std::vector<std::int32_t> lines;
    ts.reserve(t.size());
    vs.reserve(t.size());
    lines.reserve(t.size());
    size_t run = 1;
    for (size_t i : order) {
      if (!ts.empty() && t[i] == ts.back()) {
        if (policy_.duplicate_time == DuplicateTimeRepair::error)
          GT_INPUT_ERROR((InputLocation{table_.source, 0, 0, printableText(table_.time_header)}),
                         "duplicated time " + formatSeconds(t[i]) +
                             " after sorting; time must increase (the manifest may allow "
                             "repair.duplicate_time = 'drop' or 'average')");
        const bool average = policy_.duplicate_time == DuplicateTimeRepair::average;
        table_.repairs.add(average ? "duplicate_time_averaged" : "duplicate_time_dropped", 0,
                           "time " + formatSeconds(t[i]) + " repeats after sorting; " +
                               (average ? "readings averaged" : "row dropped, first kept"));
        if (average && !std::isnan(v[i])) {
          if (std::isnan(vs.back()))
            vs.back() = v[i];
          else
            vs.back() += (v[i] - vs.back()) / static_cast<double>(++run);
        }
        continue;
      }
      ts.push_back(t[i]);
      vs.push_back(v[i]);
      lines.push_back(line[i]);
      run = 1;
    }
    t.swap(ts);
    v.swap(vs);
    line.swap(lines);
  }

  // Linear interpolation in time over NaN readings; the ends take the nearest value.
  void interpolateMissing() {
    auto& t = table_.time;
    auto& v = table_.reading;
    const size_t n = v.size();
    size_t previous = n;  // last finite index
    for (size_t i = 0; i < n; ++i) {
      if (std::isnan(v[i])) continue;
      if (previous == n) {
        for (size_t j = 0; j < i; ++j) v[j] = v[i];
      } else {
        for (size_t j = previous + 1; j < i; ++j)
          v[j] = v[previous] + (v[i] - v[previous]) * (t[j] - t[previous]) / (t[i] - t[previous]);
      }
      previous = i;
    }
    if (previous == n) {
      if (n > 0)
        GT_INPUT_ERROR((InputLocation{table_.source, 0, table_.reading_column,
                                      printableText(table_.reading_header)}),
                       "every reading is missing");
      return;
    }
    for (size_t j = previous + 1; j < n; ++j) v[j] = v[previous];
  }

  const LoadCellCsvOptions& options_;
  const RepairPolicy policy_;
  LoadCellTable table_;
  csv_parser parser_{};
  bool parser_initialised_ = false;
  size_t skip_bytes_ = 0;

  bool at_line_start_ = true;    // nothing of the current line seen yet
  bool row_is_comment_ = false;  // the current row's first field starts with the comment char
  bool after_cr_ = false;        // the last thing seen was an unquoted CR (CR LF is one break)
  long long current_line_ = 1;
  long long row_line_ = 1;           // the line the current row starts on
  long long header_line_ = 1;        // the header's first line
  struct Span {                      // a field of the current row with a quoted line end
    int column;                      // 1-based
    long long line;                  // the line where its quote opened
    long long end_line;              // and the last line it reaches
  };
  std::vector<Span> spans_;  // this row's, in column order (usually none)
  long long last_line_ = 0;

  bool header_decided_ = false;
  bool units_resolved_ = false;
  bool timestamps_ = false;
  bool needs_sort_ = false;
  std::vector<std::string> first_row_;
  int field_count_ = 0;
  long long data_rows_ = 0;
  long long unplaced_raw_ = 0;  // rows dropped before the units were known
  size_t duplicates_ = 1;
  std::string time_cell_, reading_cell_;  // cell text (slow path, timestamps, errors)
  bool fast_row_ = false;                 // this row's numbers were parsed as they came
  CellNumber time_status_ = CellNumber::missing, reading_status_ = CellNumber::missing;
  double time_number_ = 0, reading_number_ = 0;
};

}  // namespace

LoadCellTable readLoadCellCsvText(std::string_view text, const std::string& source,
                                  const LoadCellCsvOptions& options) {
  CsvStream stream(source, options);
  stream.start(text.substr(0, kSniffBytes));
  stream.feed(text.data(), text.size());
  return stream.finish();
}

LoadCellTable readLoadCellCsv(const std::string& path, const LoadCellCsvOptions& options) {
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file)
    GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}),
                   std::string("cannot open the load-cell file: ") + std::strerror(errno));
  std::vector<char> block(kBlockBytes);
  CsvStream stream(path, options);
  size_t n = std::fread(block.data(), 1, block.size(), file.get());
  // Detect from whole lines of the head.
  std::string_view head(block.data(), std::min(n, kSniffBytes));
  stream.start(head);
  std::error_code size_error;
  const auto total = std::filesystem::file_size(path, size_error);
  if (!size_error) stream.reserveFor(head, total);
  while (n > 0) {
    stream.feed(block.data(), n);
    n = std::fread(block.data(), 1, block.size(), file.get());
  }
  if (std::ferror(file.get()))
    GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}), "read error on the load-cell file");
  return stream.finish();
}

}  // namespace graintwin::ingest
