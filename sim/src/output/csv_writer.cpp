#include "graintwin/sim/output/csv_writer.h"

#include "graintwin/core/atomic_file.h"
#include "graintwin/core/error.h"
#include "graintwin/sim/output/number_format.h"

namespace graintwin::sim {

namespace {

// A header cell, quoted when the wall name needs it (RFC 4180).
std::string cell(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void appendVec(std::string& row, const Vec3& v) {
  for (double c : {v.x, v.y, v.z}) {
    row += ',';
    row += formatDouble(c);
  }
}

}  // namespace

std::string wallsCsvHeader(const std::vector<WallForceHistory>& walls) {
  std::string header = "time_s";
  for (const auto& w : walls)
    for (const char* column : {"fx_N", "fy_N", "fz_N", "tx_Nm", "ty_Nm", "tz_Nm"}) {
      std::string name = w.name;
      name.append("_").append(column);
      header.append(",").append(cell(name));
    }
  return header;
}

std::string wallsCsv(const std::vector<WallForceHistory>& walls) {
  std::string text = wallsCsvHeader(walls) + "\n";
  if (walls.empty()) return text;
  const std::vector<double>& time = walls.front().time;
  for (const auto& w : walls)
    if (w.time != time || w.force.size() != time.size() || w.torque.size() != time.size())
      throw Error("wall '" + w.name + "' is recorded at other times than the first wall",
                  GT_CODE_LOCATION);
  for (size_t k = 0; k < time.size(); ++k) {
    std::string row = formatDouble(time[k]);
    for (const auto& w : walls) {
      appendVec(row, w.force[k]);
      appendVec(row, w.torque[k]);
    }
    text += row + "\n";
  }
  return text;
}

void writeWallsCsv(const std::string& path, const std::vector<WallForceHistory>& walls) {
  writeFileAtomically(path, wallsCsv(walls));
}

}  // namespace graintwin::sim
