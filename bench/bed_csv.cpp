#include "bed_csv.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <string_view>

#include "graintwin/core/error.h"

namespace graintwin::bench {

namespace {

constexpr const char* kHeader = "id,x_m,y_m,z_m,radius_m";
constexpr int kFields = 5;

// The comma-separated fields of `line` (no quoting: the format has numbers only).
std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

template <class T>
T parseField(std::string_view text, const InputLocation& where) {
  const std::string_view t = trimmed(text);
  T value{};
  const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (t.empty() || error != std::errc() || end != t.data() + t.size())
    GT_INPUT_ERROR(where, "expected a number, found '" + std::string(text) + "'");
  return value;
}

BedSphere parseRow(std::string_view line, const std::string& path, int line_number) {
  const std::vector<std::string_view> fields = splitFields(line);
  if (static_cast<int>(fields.size()) != kFields)
    GT_INPUT_ERROR((InputLocation{path, line_number, 0, ""}),
                   "expected " + std::to_string(kFields) + " fields (" + kHeader + "), found " +
                       std::to_string(fields.size()));
  static constexpr const char* names[kFields] = {"id", "x_m", "y_m", "z_m", "radius_m"};
  auto at = [&](int k) { return InputLocation{path, line_number, k + 1, names[k]}; };
  BedSphere s;
  s.id = parseField<long long>(fields[0], at(0));
  double v[4];
  for (int k = 1; k < kFields; ++k) {
    v[k - 1] = parseField<double>(fields[k], at(k));
    if (!std::isfinite(v[k - 1])) GT_INPUT_ERROR(at(k), "expected a finite number");
  }
  s.position = {v[0], v[1], v[2]};
  s.radius = v[3];
  if (!(s.radius > 0)) GT_INPUT_ERROR(at(4), "expected a radius > 0 m");
  return s;
}

}  // namespace

std::vector<BedSphere> readBedCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}), "cannot open the bed file");
  std::vector<BedSphere> bed;
  std::string line;
  bool header_seen = false;
  for (int line_number = 1; std::getline(in, line); ++line_number) {
    const std::string_view text = trimmed(line);
    if (text.empty() || text.front() == '#') continue;
    if (!header_seen) {
      if (text != kHeader)
        GT_INPUT_ERROR((InputLocation{path, line_number, 1, ""}),
                       std::string("expected the header '") + kHeader + "', found '" +
                           std::string(text) + "'");
      header_seen = true;
      continue;
    }
    bed.push_back(parseRow(text, path, line_number));
  }
  if (!header_seen) GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}), "no header and no spheres");
  if (bed.empty()) GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}), "no spheres after the header");
  return bed;
}

}  // namespace graintwin::bench
