// The load-cell CSV reader: dialects, units, repairs, and each bad input's error.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include "../input_error_of.h"
#include "graintwin/core/error.h"
#include "graintwin/ingest/iso8601.h"
#include "graintwin/ingest/load_cell_csv.h"
#include "graintwin/ingest/load_cell_signal.h"
#include "graintwin/ingest/reading_unit.h"

using namespace graintwin;
using namespace graintwin::ingest;
using graintwin::testing::inputErrorOf;
using namespace std::string_literals;

namespace {

LoadCellTable read(const std::string& text, const LoadCellCsvOptions& options = {}) {
  return readLoadCellCsvText(text, "cell.csv", options);
}

}  // namespace

TEST_CASE("header cells split into name and unit", "[csv][units]") {
  CHECK(splitHeaderCell("Force (N)").name == "Force");
  CHECK(splitHeaderCell("Force (N)").unit == "N");
  CHECK(splitHeaderCell(" mass [kg] ").unit == "kg");
  CHECK(splitHeaderCell("mass [kg] ").name == "mass");
  CHECK(splitHeaderCell("Time/ms").unit == "ms");
  CHECK(splitHeaderCell("g").unit == "g");
  CHECK(splitHeaderCell("g").name.empty());
  CHECK(splitHeaderCell("Timestamp").unit.empty());
  CHECK(findReadingUnit("lbf")->to_si == Approx(4.4482216152605));
  CHECK(findReadingUnit("\xC2\xB5s")->to_si == 1e-6);
  CHECK(findReadingUnit("kN")->quantity == Quantity::force);
  CHECK(findReadingUnit("mV")->quantity == Quantity::voltage);
  CHECK_FALSE(findReadingUnit("furlong"));
}

TEST_CASE("ISO-8601 timestamps convert to nanoseconds since 1970", "[csv][iso8601]") {
  CHECK(parseIso8601Ns("1970-01-01T00:00:00Z") == 0);
  // 2000-03-01 is day 11017 after the epoch (30 years, 7 leap days, Jan+Feb of a leap year).
  CHECK(daysFromCivil(2000, 3, 1) == 11017);
  CHECK(parseIso8601Ns("2000-03-01T00:00:01.5Z") ==
        (11017LL * 86400 + 1) * 1000000000LL + 500000000);
  CHECK(parseIso8601Ns("2000-03-01 01:00:00+01:00") == 11017LL * 86400 * 1000000000LL);
  CHECK(parseIso8601Ns("2000-03-01T00:00:00,000000001") == 11017LL * 86400 * 1000000000LL + 1);
  CHECK_FALSE(parseIso8601Ns("2001-02-29T00:00:00Z"));  // not a leap year
  CHECK_FALSE(parseIso8601Ns("2000-03-01T24:00:00Z"));
  CHECK_FALSE(parseIso8601Ns("2000-03-01T00:00:00.Z"));
  CHECK_FALSE(parseIso8601Ns("9999-03-01T00:00:00Z"));  // beyond int64 nanoseconds
}

TEST_CASE("comma CSV with a header reads time and force in SI", "[csv]") {
  const auto t = read("Time (ms),Force (N),Temp (C)\n0,0.5,20\n1,0.25,20\n2.5,-1e-3,21\n");
  CHECK(t.has_header);
  CHECK(t.dialect.delimiter == ',');
  CHECK(t.dialect.decimal == '.');
  CHECK(t.time_unit.symbol == "ms");
  CHECK(t.reading_unit.symbol == "N");
  REQUIRE(t.time.size() == 3);
  CHECK(t.time[2] == 2.5 * 1e-3);
  CHECK(t.reading[2] == -1e-3);
  CHECK(t.time_raw[2] == 2.5);
  CHECK(t.lines == 4);
}

TEST_CASE("semicolon CSV with decimal comma, comments, quotes and CRLF", "[csv]") {
  const std::string text =
      "# logger v2\r\n"
      "# started 10:00\r\n"
      "\"Zeit [s]\";\"Masse [g]\"\r\n"
      "0,000;12,5\r\n"
      "  # a comment in the middle\r\n"
      "0,001;\"13,25\"\r\n"
      "\r\n"
      "0,002;1,4e1\r\n";
  const auto t = read(text);
  CHECK(t.dialect.delimiter == ';');
  CHECK(t.dialect.decimal == ',');
  CHECK(t.comment_lines == 3);
  CHECK(t.reading_unit.symbol == "g");
  REQUIRE(t.reading.size() == 3);
  CHECK(t.reading[1] == 13.25);
  CHECK(t.reading[2] == 14.0);
  CHECK(t.time[1] == 0.001);
}

TEST_CASE("tab CSV without a header takes its units from the options", "[csv]") {
  LoadCellCsvOptions options;
  options.time_unit = "us";
  options.reading_unit = "lbf";
  const auto t = read("0\t1.0\n100\t2.0\n200\t3.0\n", options);
  CHECK_FALSE(t.has_header);
  CHECK(t.dialect.delimiter == '\t');
  REQUIRE(t.time.size() == 3);
  CHECK(t.time[1] == Approx(1e-4).epsilon(1e-15));
  CHECK(t.reading_raw[2] == 3.0);
}

TEST_CASE("columns are chosen by name, with or without the unit", "[csv]") {
  LoadCellCsvOptions options;
  options.time_column = {"t", 0};
  options.reading_column = {"LOAD", 0};
  const auto t = read("Temp (C),Load (kN),t (s)\n20,1.5,0\n20,1.75,0.5\n", options);
  CHECK(t.time_column == 3);
  CHECK(t.reading_column == 2);
  CHECK(t.reading[1] == 1.75);
  CHECK(t.reading_unit.to_si == 1000.0);
}

TEST_CASE("ISO-8601 time columns become seconds after the first sample", "[csv]") {
  const auto t = read(
      "Timestamp,Force (N)\n"
      "2026-03-01T12:00:00.000Z,1\n"
      "2026-03-01T12:00:00.001Z,2\n"
      "2026-03-01T13:00:00.0015+01:00,3\n");
  CHECK(t.time_unit.quantity == Quantity::timestamp);
  REQUIRE(t.time.size() == 3);
  CHECK(t.time[0] == 0.0);
  CHECK(t.time[1] == Approx(0.001).margin(1e-12));
  CHECK(t.time[2] == Approx(0.0015).margin(1e-12));
  CHECK(t.timestamp_ns[2] - t.timestamp_ns[0] == 1500000);
}

TEST_CASE("timestamps too far apart for int64 nanoseconds are malformed, not overflowed",
          "[csv][errors]") {
  // Found by fuzz_ingest_csv: 1726 and 2026 are more than 292 years apart.
  const auto e = inputErrorOf(
      [] { read("Timestamp,Force (N)\n1726-01-01T00:00:00Z,1\n2026-01-01T00:00:00Z,2\n"); });
  CHECK(e.location().line == 3);
  CHECK(e.location().column == 1);
  CHECK_THAT(e.detail(), Catch::Contains("more than 292 years"));
}

TEST_CASE("a file read from disk in blocks equals the same text read at once", "[csv]") {
  const std::string path = "csv_blocks_test.csv";
  std::string text = "time (s),force (N)\n";
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0, 1);
  std::vector<double> values;
  char line[96];
  for (int i = 0; i < 300000; ++i) {  // ~10 MB: several read blocks
    values.push_back(noise(rng));
    std::snprintf(line, sizeof line, "%.17g,%.17g\n", i * 1e-3, values.back());
    text += line;
  }
  {
    std::ofstream out(path, std::ios::binary);
    out << text;
  }
  const auto from_file = readLoadCellCsv(path);
  std::remove(path.c_str());
  REQUIRE(from_file.reading_raw.size() == values.size());
  CHECK(from_file.reading_raw == values);  // bit-identical
  CHECK(from_file.lines == 300001);
  CHECK(from_file.bytes == text.size());
}

// ---- each bad input gets its specific error --------------------------------------------------

TEST_CASE("a malformed number names file, line, column and header", "[csv][errors]") {
  const auto e = inputErrorOf([] { read("time (s),force (N)\n0,1\n0.1,abc\n"); });
  CHECK(e.location().file == "cell.csv");
  CHECK(e.location().line == 3);
  CHECK(e.location().column == 2);
  CHECK(e.location().key == "force (N)");
  CHECK_THAT(e.detail(), Catch::Contains("expected a number") && Catch::Contains("'abc'"));
}

TEST_CASE("a row with a missing field names where the field is missing", "[csv][errors]") {
  const auto e = inputErrorOf([] { read("time (s),force (N),x\n0,1,2\n0.1,2\n"); });
  CHECK(e.location().line == 3);
  CHECK(e.location().column == 3);
  CHECK_THAT(e.detail(), Catch::Contains("expected 3 fields separated by comma, found 2"));
}

TEST_CASE("line numbers count quoted newlines and comments", "[csv][errors]") {
  const auto e = inputErrorOf([] { read("# c\n\"time\n(s)\",force (N)\n0,1\n\n# c\n1,x\n"); });
  CHECK(e.location().line == 7);
}

TEST_CASE("line numbers are right for CRLF and for CR-only line ends", "[csv][errors]") {
  CHECK(inputErrorOf([] { read("time (s),force (N)\r\n0,1\r\n\r\n1,x\r\n"); }).location().line ==
        4);
  CHECK(inputErrorOf([] { read("time (s),force (N)\r0,1\r1,2\r2,x\r"); }).location().line == 4);
  CHECK(read("time (s),force (N)\r0,1\r1,2\r").lines == 3);
  CHECK(read("time (s),force (N)\r\n0,1\r\n1,2").lines == 3);
}

TEST_CASE("duplicated time is an error naming both lines", "[csv][errors]") {
  const auto e = inputErrorOf([] { read("time (s),force (N)\n0,1\n0.5,2\n0.5,3\n"); });
  CHECK(e.location().line == 4);
  CHECK_THAT(e.detail(), Catch::Contains("duplicated time 0.5 s (same as line 3)"));
}

TEST_CASE("time going backwards is an error", "[csv][errors]") {
  const auto e = inputErrorOf([] { read("time (s),force (N)\n0,1\n0.5,2\n0.25,3\n"); });
  CHECK(e.location().line == 4);
  CHECK_THAT(e.detail(), Catch::Contains("non-monotonic time: 0.25 s comes after 0.5 s at line 3"));
}

TEST_CASE("NaN and empty cells are errors by default", "[csv][errors]") {
  auto e = inputErrorOf([] { read("time (s),force (N)\n0,1\n0.5,NaN\n"); });
  CHECK(e.location().line == 3);
  CHECK(e.location().column == 2);
  CHECK_THAT(e.detail(), Catch::Contains("missing value (NaN or empty) in the reading column"));
  e = inputErrorOf([] { read("time (s),force (N)\n0,1\n,2\n"); });
  CHECK(e.location().column == 1);
  CHECK_THAT(e.detail(), Catch::Contains("in the time column"));
}

TEST_CASE("an empty file and a header without rows are refused", "[csv][errors]") {
  CHECK_THAT(inputErrorOf([] { read(""); }).detail(), Catch::Contains("the file is empty"));
  CHECK_THAT(inputErrorOf([] { read("# only a comment\n\n"); }).detail(),
             Catch::Contains("the file is empty"));
  CHECK_THAT(inputErrorOf([] { read("time (s),force (N)\n"); }).detail(),
             Catch::Contains("header but no data rows"));
}

TEST_CASE("a missing column is named with the header's columns", "[csv][errors]") {
  LoadCellCsvOptions options;
  options.reading_column = {"Load", 0};
  const auto e = inputErrorOf([&] { read("time (s),force (N)\n0,1\n", options); });
  CHECK_THAT(e.detail(), Catch::Contains("no reading column 'Load'") &&
                             Catch::Contains("'time (s)', 'force (N)'"));
  options.reading_column = {"", 5};
  CHECK_THAT(inputErrorOf([&] { read("time (s),force (N)\n0,1\n", options); }).detail(),
             Catch::Contains("the reading is column 5 but rows have 2 columns"));
}

TEST_CASE("unknown and missing units are refused", "[csv][errors]") {
  auto e = inputErrorOf([] { read("time (s),force (furlong)\n0,1\n"); });
  CHECK(e.location().line == 1);
  CHECK(e.location().column == 2);
  CHECK_THAT(e.detail(), Catch::Contains("unknown unit 'furlong'"));
  e = inputErrorOf([] { read("time,force\n0,1\n"); });
  CHECK_THAT(e.detail(), Catch::Contains("unknown unit: the time column states no unit"));
  LoadCellCsvOptions options;
  options.reading_unit = std::string("N");  // not = "N": GCC 12 -Wrestrict false positive
  e = inputErrorOf([&] { read("time (s),force (kN)\n0,1\n", options); });
  CHECK_THAT(e.detail(), Catch::Contains("header says the unit is 'kN'"));
  e = inputErrorOf([] { read("time (N),force (N)\n0,1\n"); });
  CHECK_THAT(e.detail(), Catch::Contains("needs a time unit"));
}

TEST_CASE("a single column or an ambiguous delimiter is refused", "[csv][errors]") {
  CHECK_THAT(inputErrorOf([] { read("time\n1\n2\n"); }).detail(),
             Catch::Contains("cannot tell the column delimiter"));
}

// ---- repairs the manifest may allow ------------------------------------------------------------

TEST_CASE("allowed repairs are made and listed", "[csv][repair]") {
  LoadCellCsvOptions options;
  options.repair.duplicate_time = DuplicateTimeRepair::average;
  options.repair.missing_value = MissingValueRepair::interpolate;
  options.repair.backward_time = BackwardTimeRepair::drop;
  options.repair.malformed_row = MalformedRowRepair::drop;
  const auto t = read(
      "time (s),force (N)\n"
      "0,1\n"
      "1,2\n"
      "1,4\n"      // duplicate: averaged with the row above -> 3
      "2,nan\n"    // interpolated between 3 (t=1) and 7 (t=3) -> 5
      "0.5,100\n"  // backwards: dropped
      "3,7\n"
      "4,x\n",  // malformed: dropped
      options);
  REQUIRE(t.time.size() == 4);
  CHECK(t.time == std::vector<double>{0, 1, 2, 3});
  CHECK(t.reading == std::vector<double>{1, 3, 5, 7});
  CHECK(t.reading_raw.size() == 7);  // raw keeps every data row
  CHECK(std::isnan(t.reading_raw[3]));
  CHECK(t.repairs.total() == 4);
  CHECK(t.repairs.counts().at("duplicate_time_averaged") == 1);
  CHECK(t.repairs.counts().at("missing_value_interpolated") == 1);
  CHECK(t.repairs.counts().at("backward_time_dropped") == 1);
  CHECK(t.repairs.counts().at("malformed_row_dropped") == 1);
  CHECK(t.repairs.listed()[0].line == 4);
}

TEST_CASE("sorting repairs backward time, then duplicates follow their rule", "[csv][repair]") {
  LoadCellCsvOptions options;
  options.repair.backward_time = BackwardTimeRepair::sort;
  options.repair.duplicate_time = DuplicateTimeRepair::drop;
  const auto t = read("time (s),force (N)\n0,1\n2,3\n1,2\n2,9\n3,4\n", options);
  CHECK(t.time == std::vector<double>{0, 1, 2, 3});
  CHECK(t.reading == std::vector<double>{1, 2, 3, 4});
  CHECK(t.repairs.counts().at("backward_time_sorted") == 1);
  CHECK(t.repairs.counts().at("duplicate_time_dropped") == 1);
}

TEST_CASE("only a limited number of repairs is listed, all are counted", "[csv][repair]") {
  LoadCellCsvOptions options;
  options.repair.missing_value = MissingValueRepair::drop;
  options.max_listed_repairs = 10;
  std::string text = "time (s),force (N)\n";
  for (int i = 0; i < 1000; ++i) text += std::to_string(i) + (i % 2 ? ",NA\n" : ",1\n");
  const auto t = read(text, options);
  CHECK(t.time.size() == 500);
  CHECK(t.repairs.total() == 500);
  CHECK(t.repairs.listed().size() == 10);
  const auto lines = t.repairs.describe();
  CHECK_THAT(lines.back(), Catch::Contains("490 more not listed (500 in all)"));
}

// ---- review of the reader's errors -------------------------------------------------------------

TEST_CASE("rows dropped before the units are known go to the timestamp array", "[csv][repair]") {
  LoadCellCsvOptions options;
  options.repair.malformed_row = MalformedRowRepair::drop;
  const auto t = read(
      "time,force (N)\n"
      "2026-03-01T12:00:00.000Z,1,5\n"  // malformed (3 fields) before any unit is resolved
      "2026-03-01T12:00:00.001Z,2\n"
      "2026-03-01T12:00:00.002Z,3\n",
      options);
  CHECK(t.time_unit.quantity == Quantity::timestamp);
  CHECK(t.time_raw.empty());
  REQUIRE(t.timestamp_ns.size() == 3);  // one entry per data row, like reading_raw
  CHECK(t.reading_raw.size() == 3);
  CHECK(t.timestamp_ns[0] == INT64_MIN);
  CHECK(std::isnan(t.reading_raw[0]));
  CHECK(t.reading_raw[1] == 2);
  CHECK(t.time.size() == 2);
}

TEST_CASE("an unbalanced quote in a number column names the line it opens on", "[csv][errors]") {
  const std::string text = "time (s),force (N)\n0,1\n1,\"2\n2,3\n3,4\n4,5\n";
  auto e = inputErrorOf([&] { read(text); });
  CHECK(e.location().line == 3);
  CHECK(e.location().column == 2);
  CHECK_THAT(e.detail(), Catch::Contains("unbalanced quote") &&
                             Catch::Contains("opened on line 3 runs on to line 6"));
  // Not a droppable malformed row: dropping it would drop the rows it swallowed.
  LoadCellCsvOptions options;
  options.repair.malformed_row = MalformedRowRepair::drop;
  e = inputErrorOf([&] { read(text, options); });
  CHECK(e.location().line == 3);
  // A quoted line end in the header stays allowed.
  CHECK(read("\"time\n(s)\",force (N)\n0,1\n1,2\n").time.size() == 2);
}

TEST_CASE("non-printable bytes are escaped in messages; UTF-16 is named", "[csv][errors]") {
  auto e = inputErrorOf([] {
    read(
        "time (s),force (N)\n0,1\n1,\0"
        "3.5\n"s);
  });
  CHECK(e.location().line == 3);
  CHECK_THAT(e.detail(), Catch::Contains("'\\x003.5'"));
  e = inputErrorOf([] { read("time (s),force (N)\0\n0,1\n"s); });
  CHECK(e.detail().find('\0') == std::string::npos);  // what() would stop at a raw NUL
  CHECK_THAT(std::string(e.what()), Catch::Contains("force (N)\\x00"));
  e = inputErrorOf([] { read("\xFF\xFEt\0i\0m\0e\0,\0f\0\n\0"s); });
  CHECK(e.location().file == "cell.csv");
  CHECK_THAT(e.detail(), Catch::Contains("UTF-16 (byte-order mark FF FE)") &&
                             Catch::Contains("expected UTF-8"));
  e = inputErrorOf([] { read("\xFE\xFF\0t\0i\0m\0e"s); });
  CHECK_THAT(e.detail(), Catch::Contains("UTF-16 (byte-order mark FE FF)"));
}

TEST_CASE("header errors name the header's line after comment lines", "[csv][errors]") {
  const auto e =
      inputErrorOf([] { read("# logger v2\n# site A\ntime (s),force (furlong)\n0,1\n"); });
  CHECK(e.location().line == 3);
  CHECK(e.location().column == 2);
  CHECK_THAT(e.detail(), Catch::Contains("unknown unit 'furlong'"));
}

TEST_CASE("missing-value cells in a timestamp column are missing, not malformed", "[csv][errors]") {
  const std::string text =
      "time,force (N)\n2026-03-01T12:00:00.000Z,1\nnull,2\nN/A,3\n-,4\n"
      "2026-03-01T12:00:00.004Z,5\n";
  const auto e = inputErrorOf([&] { read(text); });
  CHECK(e.location().line == 3);
  CHECK_THAT(e.detail(), Catch::Contains("missing value") && Catch::Contains("time column"));
  LoadCellCsvOptions options;
  options.repair.missing_value = MissingValueRepair::drop;
  const auto t = read(text, options);
  CHECK(t.time == std::vector<double>{0, 0.004});
  CHECK(t.repairs.counts().at("missing_value_dropped") == 3);
  CHECK(t.repairs.counts().count("malformed_row_dropped") == 0);
}

TEST_CASE("numbers beyond a double's range are called out of range", "[csv][errors]") {
  for (const std::string cell : {"1e400", "-1e400", "1e-400"}) {
    const std::string text = "time (s),force (N)\n0,1\n1," + cell + "\n";
    const std::string expected = "'" + cell + "' is out of range for a double";
    const auto e = inputErrorOf([&] { read(text); });
    CHECK(e.location().line == 3);
    CHECK(e.location().column == 2);
    CHECK_THAT(e.detail(), Catch::Contains(expected));
    CHECK_THAT(e.detail(), !Catch::Contains("expected a number"));
  }
  const auto e = inputErrorOf([] { read("time (s),force (N)\n0,1\n1e999,1\n"); });
  CHECK(e.location().column == 1);
  CHECK_THAT(e.detail(), Catch::Contains("'1e999' is out of range for a double"));
  CHECK(read("time (s),force (N)\n0,1\n1,1e-310\n").reading[1] == 1e-310);  // subnormal: fine
}

TEST_CASE("a reading whose force overflows is refused at its line", "[csv][errors]") {
  LoadCellInfo lc;
  // Line 4, after a comment: the line of the row, not its index.
  const auto table = read("time (s),force (kN)\n0,1\n# c\n1,1e306\n2,3\n");
  const auto conversion = forceConversion(table, lc, "m.toml");
  const auto e = inputErrorOf([&] { convertToForce(table, conversion); });
  CHECK(e.location().file == "cell.csv");
  CHECK(e.location().line == 4);
  CHECK(e.location().key == "force (kN)");
  CHECK_THAT(e.detail(), Catch::Contains("not a finite double"));
  CHECK(convertToForce(read("time (s),force (kN)\n0,1\n1,2\n"), conversion).value[1] == 2000);
}

// ---- second review: quoted line ends in any cell, line numbers after repairs ------------------

// Time in column 1, a note in column 2, the reading in column 3.
LoadCellCsvOptions readingInColumn3() {
  LoadCellCsvOptions options;
  options.reading_column = {"", 3};
  return options;
}

TEST_CASE("an unbalanced quote in a column that is not read is an error at its line",
          "[csv][errors]") {
  // The note column's quote swallows every following row.
  const std::string text = "time (s),note,force (N)\n0,a,1\n1,\"b,2\n2,c,3\n3,d,4\n";
  auto e = inputErrorOf([&] { read(text, readingInColumn3()); });
  CHECK(e.location().line == 3);
  CHECK(e.location().column == 2);
  CHECK(e.location().key == "note");
  CHECK_THAT(e.detail(), Catch::Contains("unbalanced quote") &&
                             Catch::Contains("opened on line 3 runs on to line 5") &&
                             Catch::Contains("may not span lines"));
  LoadCellCsvOptions options = readingInColumn3();
  options.repair.malformed_row = MalformedRowRepair::drop;
  CHECK(inputErrorOf([&] { read(text, options); }).location().line == 3);
  // A closed quote with a line end in a data cell is refused the same way (a multi-line note
  // cannot be told from a quote left open that a later quote closes).
  e = inputErrorOf(
      [] { read("time (s),note,force (N)\n0,a,1\n1,\"b\nc\",2\n2,d,3\n", readingInColumn3()); });
  CHECK(e.location().line == 3);
  CHECK_THAT(e.detail(), Catch::Contains("opened on line 3 runs on to line 4"));
  // Without a header too (the first row is data, decided when it ends).
  LoadCellCsvOptions no_header = readingInColumn3();
  no_header.time_unit = "s";
  no_header.reading_unit = "N";
  no_header.dialect.header = HeaderMode::absent;
  e = inputErrorOf([&] { read("0,\"a\nb\",1\n1,c,2\n", no_header); });
  CHECK(e.location().line == 1);
  CHECK(e.location().column == 2);
}

TEST_CASE("a reading's unbalanced quote after a multi-line cell in the same row is found",
          "[csv][errors]") {
  // The note spans lines 2-3 (closed); the reading's quote opens on line 3 and never closes.
  const auto e = inputErrorOf(
      [] { read("time (s),note,force (N)\n0,\"x\ny\",\"1\n2,c,3\n3,d,4\n", readingInColumn3()); });
  CHECK(e.location().line == 3);
  CHECK(e.location().column == 3);
  CHECK(e.location().key == "force (N)");
  CHECK_THAT(e.detail(), Catch::Contains("unbalanced quote") &&
                             Catch::Contains("opened on line 3 runs on to line 5") &&
                             Catch::Contains("reading column"));
}

TEST_CASE("a quoted line end in a comment line is an error, not swallowed rows", "[csv][errors]") {
  const auto e = inputErrorOf([] { read("time (s),force (N)\n0,1\n# note,\"x\n1,2\n2,3\n3,4\n"); });
  CHECK(e.location().line == 3);
  CHECK_THAT(e.detail(), Catch::Contains("unbalanced quote") &&
                             Catch::Contains("comment line may not hold a quoted line end"));
}

TEST_CASE("row line numbers stay aligned after the sort and average repairs", "[csv][repair]") {
  static_assert(sizeof(decltype(LoadCellTable::line)::value_type) == 4, "32-bit line numbers");
  LoadCellInfo lc;
  const auto force = [&](const LoadCellTable& t) {
    return inputErrorOf([&] { convertToForce(t, forceConversion(t, lc, "m.toml")); });
  };
  LoadCellCsvOptions sort;
  sort.repair.backward_time = BackwardTimeRepair::sort;
  // The overflowing reading (line 4) moves before line 3's row.
  auto t = read("time (s),force (kN)\n0,1\n2,3\n1,1e306\n3,4\n", sort);
  CHECK(t.time == std::vector<double>{0, 1, 2, 3});
  CHECK(t.line == std::vector<std::int32_t>{2, 4, 3, 5});
  CHECK(force(t).location().line == 4);

  LoadCellCsvOptions average;
  average.repair.duplicate_time = DuplicateTimeRepair::average;
  t = read("time (s),force (kN)\n0,1\n1,2\n1,4\n# c\n2,1e306\n", average);
  CHECK(t.line == std::vector<std::int32_t>{2, 3, 6});
  CHECK(force(t).location().line == 6);

  // Both: sorted, then the times equal after sorting averaged (the first row's line kept).
  LoadCellCsvOptions both;
  both.repair.backward_time = BackwardTimeRepair::sort;
  both.repair.duplicate_time = DuplicateTimeRepair::average;
  t = read("time (s),force (kN)\n0,1\n2,3\n1,2\n2,5\n3,4\n1.5,1e306\n", both);
  CHECK(t.time == std::vector<double>{0, 1, 1.5, 2, 3});
  CHECK(t.reading[3] == 4);
  CHECK(t.line == std::vector<std::int32_t>{2, 4, 7, 3, 6});
  CHECK(force(t).location().line == 7);
}
