#include "graintwin/ingest/manifest.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "graintwin/core/config.h"
#include "graintwin/core/error.h"
#include "graintwin/core/frame_numbering.h"
#include "graintwin/core/units.h"
#include "graintwin/ingest/iso8601.h"

namespace graintwin::ingest {

namespace {

constexpr size_t kMaxManifestBytes = 1 << 20;
constexpr double kMaxFrameCount = 1e7;  // frames in one sequence

// A number given under `key` of the rig sub-table `t` (named `table` in the record), in the
// unit its key names; listed as a rig parameter and returned in SI (`to_si` per unit).
double rigNumber(const ConfigTable& t, RigDescription& rig, const std::string& table,
                 const char* key, const char* unit, double to_si, Range range) {
  const double value = t.number(key, range);
  rig.parameters.push_back({table + "." + key, value, unit});
  return value * to_si;
}

double lengthMm(const ConfigTable& t, RigDescription& rig, const std::string& table,
                const char* key, Range range = Range::positive()) {
  return rigNumber(t, rig, table, key, "mm", units::mm, range);
}

// Optional geometric keys of the simulator's rig descriptions, recorded when the lab states them.
void optionalNumbers(const ConfigTable& t, RigDescription& rig, const std::string& table,
                     const std::vector<std::pair<const char*, const char*>>& keys_and_units) {
  for (const auto& [key, unit] : keys_and_units)
    if (t.contains(key)) rigNumber(t, rig, table, key, unit, 1.0, Range::nonNegative());
}

// Slump tester, in the tables of datasets/rigs/slump-*.toml: [rig.tube], [rig.fill],
// [rig.release], [rig.base].
void readSlump(const ConfigTable& t, RigDescription& rig) {
  const ConfigTable tube = t.table("tube");
  rig.tube_inner_diameter = lengthMm(tube, rig, "tube", "inner_diameter_mm");
  optionalNumbers(tube, rig, "tube", {{"length_mm", "mm"}, {"gap_mm", "mm"}});
  const ConfigTable fill = t.table("fill");
  rig.fill_height = lengthMm(fill, rig, "fill", "height_mm");
  const ConfigTable release = t.table("release");
  rig.release = release.choice("type", "swing_arm", {"swing_arm", "lift"});
  if (rig.release == "lift")
    rig.lift_speed =
        rigNumber(release, rig, "release", "lift_speed_mm_s", "mm/s", units::mm, Range::positive());
  optionalNumbers(release, rig, "release",
                  {{"pivot_height_mm", "mm"},
                   {"pivot_offset_mm", "mm"},
                   {"swing_speed_deg_s", "deg/s"},
                   {"swing_angle_deg", "deg"},
                   {"lift_distance_mm", "mm"}});
  const ConfigTable base = t.table("base");
  rig.base = base.choice("type", "granular", {"granular", "plate"});
  rig.base_diameter = lengthMm(base, rig, "base", "diameter_mm");
  if (rig.base_diameter < rig.tube_inner_diameter)
    base.fail("diameter_mm", "the base must be at least as wide as the tube (" +
                                 std::to_string(rig.tube_inner_diameter / units::mm) + " mm)");
}

// Flat-bottomed hopper: [rig.hopper], [rig.platform], optional [rig.fill].
void readHopper(const ConfigTable& t, RigDescription& rig) {
  const ConfigTable hopper = t.table("hopper");
  const bool round = hopper.contains("inner_diameter_mm");
  if (round == hopper.contains("inner_width_mm"))
    hopper.fail(round ? "inner_width_mm" : "inner_diameter_mm",
                "give exactly one of inner_diameter_mm (round) or inner_width_mm (square)");
  const double size = round ? lengthMm(hopper, rig, "hopper", "inner_diameter_mm")
                            : lengthMm(hopper, rig, "hopper", "inner_width_mm");
  (round ? rig.hopper_inner_diameter : rig.hopper_inner_width) = size;
  rig.opening_diameter = lengthMm(hopper, rig, "hopper", "opening_diameter_mm");
  if (rig.opening_diameter >= size)
    hopper.fail("opening_diameter_mm", "the opening must be smaller than the hopper (" +
                                           std::to_string(size / units::mm) + " mm)");
  rig.drop_height = lengthMm(t.table("platform"), rig, "platform", "drop_height_mm");
  if (const auto fill = t.optionalTable("fill")) {
    if (fill->contains("height_mm")) rig.fill_height = lengthMm(*fill, rig, "fill", "height_mm");
    if (fill->contains("mass_kg"))
      rig.fill_mass = rigNumber(*fill, rig, "fill", "mass_kg", "kg", 1.0, Range::positive());
  }
}

void readDrum(const ConfigTable& t, RigDescription& rig) {
  const ConfigTable drum = t.table("drum");
  rig.drum_diameter = lengthMm(drum, rig, "drum", "diameter_mm");
  rig.drum_depth = lengthMm(drum, rig, "drum", "depth_mm");
  rig.rotation_speed =
      rigNumber(drum, rig, "drum", "rotation_rpm", "rpm", units::rpm, Range::positive());
  // Absent: measured from the recording's image (the occupied share of the drum's window).
  if (drum.contains("fill_fraction"))
    rig.fill_fraction = rigNumber(drum, rig, "drum", "fill_fraction", "-", 1.0, Range::open(0, 1));
}

RigDescription readRig(const ConfigTable& root) {
  const ConfigTable t = root.table("rig");
  RigDescription rig;
  std::vector<std::string> names = rigTypeNames();
  names.push_back("drum");  // the simulator's name of the rotating drum
  const std::string type = t.choice("type", names);
  for (size_t i = 0; i < rigTypeNames().size(); ++i)
    if (rigTypeNames()[i] == type) rig.type = static_cast<RigType>(i);
  if (type == "drum") rig.type = RigType::rotating_drum;
  rig.name = t.string("name", "");
  switch (rig.type) {
    case RigType::slump:
      readSlump(t, rig);
      break;
    case RigType::hopper:
      readHopper(t, rig);
      break;
    case RigType::drop_test:
      rig.drop_height = lengthMm(t.table("drop"), rig, "drop", "height_mm");
      break;
    case RigType::inclined_plane:
      if (const auto plane = t.optionalTable("plane")) rig.surface = plane->string("surface", "");
      break;
    case RigType::rotating_drum:
      readDrum(t, rig);
      break;
  }
  return rig;
}

MaterialInfo readMaterial(const ConfigTable& root) {
  const ConfigTable t = root.table("material");
  MaterialInfo m;
  m.name = t.string("name");
  m.moisture_wb = t.number("moisture_wb_percent", 0.0, Range::rightOpen(0, 100)) / 100.0;
  m.top_size = t.number("top_size_mm", 0.0, Range::nonNegative()) * units::mm;
  m.material_file = t.string("material_file", "");
  return m;
}

// A whole pixel count (or coordinate) of at most kMaxPixels in magnitude, as an int.
constexpr double kMaxPixels = 1e7;
int pixelCount(const ConfigTable& t, const char* key, const std::vector<double>& v, size_t i) {
  if (v[i] != std::floor(v[i])) t.fail(key, "expected whole pixels, found " + std::to_string(v[i]));
  if (std::abs(v[i]) > kMaxPixels)
    t.fail(key, "expected at most 10000000 px, found " + std::to_string(v[i]));
  return static_cast<int>(v[i]);
}

void readScaleReference(const ConfigTable& r, const CameraInfo& c, PixelScale& scale) {
  scale.reference = r.choice("kind", {"points", "aruco", "checkerboard", "reference_width"});
  if (scale.reference == "points") {
    scale.reference_length = r.number("length_mm", Range::positive()) * units::mm;
    const auto p = r.numbers("points_px", Range::nonNegative());
    if (p.size() != 4)
      r.fail("points_px",
             "expected [x1, y1, x2, y2], found " + std::to_string(p.size()) + " numbers");
    for (int i = 0; i < 4; ++i) scale.reference_points_px[i] = p[i];
    if (p[0] > c.width_px || p[2] > c.width_px || p[1] > c.height_px || p[3] > c.height_px)
      r.fail("points_px", "a point lies outside the image");
    const double distance = std::hypot(p[2] - p[0], p[3] - p[1]);
    if (distance < 1) r.fail("points_px", "the two points must be at least 1 px apart");
    scale.m_per_px = scale.reference_length / distance;
  } else if (scale.reference == "aruco") {
    scale.aruco_dictionary = r.string("dictionary", "DICT_4X4_50");
    scale.reference_length = r.number("length_mm", Range::positive()) * units::mm;
  } else if (scale.reference == "checkerboard") {
    const auto corners = r.numbers("inner_corners", Range::closed(2, 1000));
    if (corners.size() != 2) r.fail("inner_corners", "expected [columns, rows]");
    for (size_t i = 0; i < 2; ++i)
      scale.inner_corners[i] = pixelCount(r, "inner_corners", corners, i);
    scale.square_size = r.number("square_mm", Range::positive()) * units::mm;
  } else {
    scale.reference_length = r.number("length_mm", Range::positive()) * units::mm;
    const auto band = r.numbers("band_px", Range::nonNegative());
    if (band.size() != 4) r.fail("band_px", "expected [x, y, width, height]");
    for (size_t i = 0; i < 4; ++i) scale.band_px[i] = pixelCount(r, "band_px", band, i);
    if (scale.band_px[2] < 1 || scale.band_px[3] < 1) r.fail("band_px", "expected a positive size");
  }
  scale.image = r.string("image", "");
}

CameraIntrinsics readIntrinsics(const ConfigTable& t) {
  CameraIntrinsics in;
  in.present = true;
  in.fx = t.number("fx", Range::positive());
  in.fy = t.number("fy", Range::positive());
  in.cx = t.number("cx", Range::any());
  in.cy = t.number("cy", Range::any());
  if (t.contains("distortion")) {
    in.distortion = t.numbers("distortion");
    const size_t n = in.distortion.size();
    if (n != 4 && n != 5 && n != 8 && n != 12 && n != 14)
      t.fail("distortion", "expected 4, 5, 8, 12 or 14 coefficients, found " + std::to_string(n));
  }
  return in;
}

// The [camera] table; the keys are shared with vision's camera reader (docs/manifest.md).
// `fps_required`: false for a recording of one time-averaged image only.
CameraInfo readCamera(const ConfigTable& root, bool fps_required) {
  CameraInfo c;
  const auto t = root.optionalTable("camera");
  if (!t) return c;
  c.present = true;
  c.fps = fps_required || t->contains("fps") ? t->number("fps", Range::positive()) : 0;
  const auto resolution = t->numbers("resolution_px", Range::closed(1, 65536));
  if (resolution.size() != 2)
    t->fail("resolution_px",
            "expected [width, height], found " + std::to_string(resolution.size()) + " numbers");
  c.width_px = pixelCount(*t, "resolution_px", resolution, 0);
  c.height_px = pixelCount(*t, "resolution_px", resolution, 1);
  c.model = t->string("model", "");
  c.serial = t->string("serial", "");
  c.lens = t->string("lens", "");
  c.notes = t->string("notes", "");
  c.exposure = t->number("exposure_us", 0.0, Range::nonNegative()) * units::us;

  const int given = int(t->contains("mm_per_px")) + int(t->contains("px_per_mm")) +
                    int(t->contains("scale_reference"));
  if (given != 1)
    t->fail("mm_per_px",
            "give the pixel scale exactly once: camera.mm_per_px, camera.px_per_mm "
            "or a [camera.scale_reference] table");
  if (t->contains("mm_per_px"))
    c.scale.m_per_px = t->number("mm_per_px", Range::positive()) * units::mm;
  if (t->contains("px_per_mm"))
    c.scale.m_per_px = units::mm / t->number("px_per_mm", Range::positive());
  if (const auto reference = t->optionalTable("scale_reference"))
    readScaleReference(*reference, c, c.scale);

  if (t->contains("roi_px")) {
    const auto roi = t->numbers("roi_px", Range::nonNegative());
    if (roi.size() != 4)
      t->fail("roi_px",
              "expected [x, y, width, height], found " + std::to_string(roi.size()) + " numbers");
    for (size_t i = 0; i < 4; ++i) c.roi_px[i] = pixelCount(*t, "roi_px", roi, i);
    if (c.roi_px[2] < 1 || c.roi_px[3] < 1)
      t->fail("roi_px", "the region must be at least 1 px wide and high");
    if (c.roi_px[0] + c.roi_px[2] > c.width_px || c.roi_px[1] + c.roi_px[3] > c.height_px)
      t->fail("roi_px", "the region [x, y, width, height] extends outside the " +
                            std::to_string(c.width_px) + " x " + std::to_string(c.height_px) +
                            " image");
    c.has_roi = true;
  }
  if (t->contains("base_row_px")) {
    c.base_row_px = t->number("base_row_px", Range::nonNegative());
    if (*c.base_row_px >= c.height_px) t->fail("base_row_px", "the base row lies below the image");
  }
  if (t->contains("origin_px")) {
    const auto o = t->numbers("origin_px");
    if (o.size() != 2) t->fail("origin_px", "expected [u, v]");
    c.origin_px = std::array<double, 2>{o[0], o[1]};
  }
  if (const auto intrinsics = t->optionalTable("intrinsics"))
    c.intrinsics = readIntrinsics(*intrinsics);
  return c;
}

char singleChar(const ConfigTable& t, const char* key, const std::string& value) {
  if (value.size() != 1) t.fail(key, "expected a single character, found '" + value + "'");
  return value[0];
}

void readCsvDialect(const ConfigTable& t, CsvDialect& d) {
  const std::string delimiter = t.choice("delimiter", "auto", {"auto", ",", ";", "tab"});
  d.delimiter = delimiter == "auto" ? 0 : delimiter == "tab" ? '\t' : delimiter[0];
  const std::string decimal = t.choice("decimal", "auto", {"auto", ".", ","});
  d.decimal = decimal == "auto" ? 0 : decimal[0];
  const std::string header = t.choice("header", "auto", {"auto", "present", "absent"});
  d.header = header == "auto"      ? HeaderMode::detect
             : header == "present" ? HeaderMode::present
                                   : HeaderMode::absent;
  const std::string comment = t.string("comment", "#");
  d.comment = comment.empty() ? 0 : singleChar(t, "comment", comment);
  if (d.comment == '"' || (d.delimiter != 0 && d.comment == d.delimiter))
    t.fail("comment", "the comment character must differ from the quote and the delimiter");
  if (d.delimiter == ',' && d.decimal == ',')
    t.fail("decimal",
           "a decimal comma with a comma delimiter needs quoted numbers; set "
           "decimal = \"auto\" to detect it from quoted fields");
}

ColumnSelector readColumn(const ConfigTable& t, const char* name_key, const char* number_key,
                          int fallback) {
  if (t.contains(name_key) && t.contains(number_key))
    t.fail(number_key, std::string("give either ") + name_key + " or " + number_key + ", not both");
  if (t.contains(name_key)) {
    const std::string name = t.string(name_key);
    if (name.empty()) t.fail(name_key, "expected a column name, found an empty string");
    return {name, 0};
  }
  return {"", static_cast<int>(t.integer(number_key, fallback, Range::closed(1, 10000)))};
}

void readRepairs(const ConfigTable& t, RepairPolicy& r) {
  const auto repair = t.optionalTable("repair");
  if (!repair) return;
  r.missing_value = missingValueRepairFromName(
      repair->choice("missing_value", "error", missingValueRepairNames()));
  r.duplicate_time = duplicateTimeRepairFromName(
      repair->choice("duplicate_time", "error", duplicateTimeRepairNames()));
  r.backward_time = backwardTimeRepairFromName(
      repair->choice("backward_time", "error", backwardTimeRepairNames()));
  r.malformed_row = malformedRowRepairFromName(
      repair->choice("malformed_row", "error", malformedRowRepairNames()));
}

void checkUnitKey(const ConfigTable& t, const char* key, const std::string& symbol, bool time) {
  if (symbol.empty()) return;
  const auto unit = findReadingUnit(symbol);
  if (!unit) t.fail(key, "unknown unit '" + symbol + "'; known units: " + knownUnitSymbols());
  const bool is_time = unit->quantity == Quantity::time || unit->quantity == Quantity::timestamp;
  if (is_time != time)
    t.fail(key, "'" + symbol + "' is a " + quantityName(unit->quantity) + " unit; expected " +
                    (time ? "a time unit" : "a force, mass, voltage or counts unit"));
}

void readCalibration(const ConfigTable& t, LoadCellInfo& lc) {
  lc.has_calibration = t.contains("calibration_factor");
  // Negative factors are allowed (a bridge wired the other way round); the bound keeps the
  // force of any sensible reading a finite double.
  lc.calibration_factor = t.number("calibration_factor", 1.0, Range::closed(-1e12, 1e12));
  if (lc.calibration_factor == 0)
    t.fail("calibration_factor", "the calibration factor cannot be 0");
  lc.calibration_unit = t.string("calibration_unit", "");
  lc.calibration_offset = t.number("calibration_offset", 0.0, Range::any());
  if (!lc.calibration_unit.empty()) {
    if (!lc.has_calibration)
      t.fail("calibration_unit", "calibration_unit without calibration_factor");
    const auto slash = lc.calibration_unit.find('/');
    const auto out = findReadingUnit(lc.calibration_unit.substr(0, slash));
    const auto in = slash == std::string::npos
                        ? std::nullopt
                        : findReadingUnit(lc.calibration_unit.substr(slash + 1));
    if (!out || !in || (out->quantity != Quantity::force && out->quantity != Quantity::mass) ||
        in->quantity == Quantity::time || in->quantity == Quantity::timestamp)
      t.fail("calibration_unit",
             "expected OUTPUT/INPUT with a force or mass unit over a reading "
             "unit, e.g. 'N/mV', 'kg/V', 'N/counts'; found '" +
                 lc.calibration_unit + "'");
  }
  lc.gravity = t.number("gravity_m_s2", units::standard_gravity, Range::closed(9.7, 9.9));
}

LoadCellInfo readLoadCell(const ConfigTable& root) {
  LoadCellInfo lc;
  const auto t = root.optionalTable("load_cell");
  if (!t) return lc;
  lc.present = true;
  lc.sampling_rate = t->number("sampling_rate_hz", 0.0, Range::rightOpen(0, 1e7));
  readCsvDialect(*t, lc.csv.dialect);
  lc.csv.time_column = readColumn(*t, "time_column", "time_column_number", 1);
  lc.csv.reading_column = readColumn(*t, "reading_column", "reading_column_number", 2);
  lc.csv.time_unit = t->string("time_unit", "");
  lc.csv.reading_unit = t->string("reading_unit", "");
  checkUnitKey(*t, "time_unit", lc.csv.time_unit, true);
  checkUnitKey(*t, "reading_unit", lc.csv.reading_unit, false);
  readCalibration(*t, lc);
  readRepairs(*t, lc.csv.repair);
  return lc;
}

// files.frame_count and files.missing_frames (whole frame numbers, each listed once).
void readFrameCounts(const ConfigTable& t, FileRefs& f) {
  f.frame_count = t.integer("frame_count", 0, Range::closed(1, kMaxFrameCount));
  if (t.contains("missing_frames")) {
    for (double k : t.numbers("missing_frames", Range::closed(0, 1e9))) {
      if (k != std::floor(k)) t.fail("missing_frames", "expected whole frame numbers");
      f.missing_frames.push_back(static_cast<long long>(k));
    }
    std::vector<long long> sorted = f.missing_frames;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      t.fail("missing_frames", "a frame number is listed twice");
  }
  if (f.frames.empty() && (t.contains("frame_count") || t.contains("missing_frames")))
    t.fail(t.contains("frame_count") ? "frame_count" : "missing_frames",
           "frame_count and missing_frames describe files.frames, which is not given");
}

FileRefs readFiles(const ConfigTable& root) {
  FileRefs f;
  const auto t = root.optionalTable("files");
  if (!t) return f;
  f.load_cell_csv = t->string("load_cell_csv", "");
  f.frames = t->string("frames", "");
  f.video = t->string("video", "");
  f.averaged_image = t->string("averaged_image", "");
  f.first_frame = static_cast<int>(t->integer("first_frame", -1, Range::closed(-1, 1e9)));
  if (!f.frames.empty()) {
    if (!isFramePattern(f.frames))
      t->fail("frames",
              "expected exactly one %d or %0Nd conversion and no other '%' "
              "(e.g. frames/frame_%05d.png)");
  }
  if (!f.frames.empty() && !f.video.empty())
    t->fail("video", "give either files.frames or files.video, not both");
  if (f.first_frame >= 0 && f.frames.empty())
    t->fail("first_frame", "first_frame without files.frames");
  readFrameCounts(*t, f);
  return f;
}

EventHints readEvents(const ConfigTable& root) {
  EventHints e;
  const auto t = root.optionalTable("events");
  if (!t) return e;
  if (t->contains("gate_open_time_s"))
    e.gate_open_time = t->number("gate_open_time_s", Range::any());
  if (t->contains("gate_open_timestamp")) {
    e.gate_open_timestamp = t->string("gate_open_timestamp");
    if (!parseIso8601Ns(*e.gate_open_timestamp))
      t->fail("gate_open_timestamp",
              "expected an ISO-8601 date-time such as 2026-03-01T12:00:00.250Z");
    if (e.gate_open_time)
      t->fail("gate_open_timestamp", "give either gate_open_time_s or gate_open_timestamp");
  }
  if (t->contains("release_frame"))
    e.release_frame = t->integer("release_frame", Range::nonNegative());
  if (t->contains("release_time_s"))
    e.release_time = t->number("release_time_s", Range::nonNegative());
  return e;
}

AnalysisSettings readAnalysis(const ConfigTable& root) {
  AnalysisSettings a;
  const auto t = root.optionalTable("analysis");
  if (!t) return a;
  a.onset.median_window = static_cast<int>(t->integer("median_window", 5, Range::closed(1, 101)));
  if (a.onset.median_window % 2 == 0) t->fail("median_window", "expected an odd number of samples");
  a.onset.threshold_sigma = t->number("threshold_sigma", 5.0, Range::closed(1, 100));
  a.onset.persistence = static_cast<int>(t->integer("persistence", 5, Range::closed(1, 1000)));
  if (t->contains("flow_fit_window")) {
    const auto w = t->numbers("flow_fit_window", Range::open(0, 1));
    if (w.size() != 2 || w[0] >= w[1])
      t->fail("flow_fit_window",
              "expected [low, high] fractions of the discharged mass, 0 < low < high < 1");
    a.flow_fit_low = w[0];
    a.flow_fit_high = w[1];
  }
  a.settle_window = t->number("settle_window_s", 0.0, Range::nonNegative());
  return a;
}

void checkDate(const ConfigTable& t, const std::string& date) {
  int y, m, d;
  char rest = 0;
  const bool date_only = std::sscanf(date.c_str(), "%4d-%2d-%2d%c", &y, &m, &d, &rest) == 3 &&
                         date.size() == 10 && parseIso8601Ns(date + "T00:00:00Z");
  if (!date_only && !parseIso8601Ns(date))
    t.fail("date", "expected an ISO-8601 date (\"2026-03-01\") or date-time, found '" + date + "'");
}

void checkConsistency(const ConfigTable& root, const ExperimentManifest& m) {
  if (m.rig.type == RigType::hopper) {
    if (!m.load_cell.present)
      root.fail("load_cell", "a hopper experiment needs a [load_cell] table");
    if (m.files.load_cell_csv.empty())
      root.fail("files", "a hopper experiment needs files.load_cell_csv");
  }
  if (!m.files.load_cell_csv.empty() && !m.load_cell.present)
    root.fail("load_cell", "files.load_cell_csv is given but there is no [load_cell] table");
  if ((!m.files.frames.empty() || !m.files.video.empty()) && !m.camera.present)
    root.fail("camera", "frames or a video are given but there is no [camera] table");
  if (!m.files.averaged_image.empty() && !m.camera.present)
    root.fail("camera", "files.averaged_image is given but there is no [camera] table");
  if (m.events.release_frame && m.files.frames.empty() && m.files.video.empty())
    root.fail("events", "events.release_frame is given but there are no frames or video");
}

}  // namespace

std::vector<std::string> rigTypeNames() {
  return {"hopper", "slump", "drop_test", "inclined_plane", "rotating_drum"};
}

std::string rigTypeName(RigType type) {
  return rigTypeNames()[static_cast<size_t>(type)];
}

ExperimentManifest parseManifest(std::string_view text, const std::string& source) {
  if (text.size() > kMaxManifestBytes)
    GT_INPUT_ERROR((InputLocation{source, 0, 0, ""}), "the manifest is larger than 1 MiB");
  const ConfigTable root = ConfigTable::fromString(text, source);
  ExperimentManifest m;
  m.source = source;
  m.text = std::string(text);
  m.schema_version = static_cast<int>(root.integer("schema_version", Range::closed(1, 1e6)));
  if (m.schema_version != kManifestSchemaVersion)
    root.fail("schema_version", "manifest schema version " + std::to_string(m.schema_version) +
                                    " is not supported; this graintwin reads version " +
                                    std::to_string(kManifestSchemaVersion));
  const ConfigTable experiment = root.table("experiment");
  m.id = experiment.string("id");
  if (m.id.empty()) experiment.fail("id", "expected a non-empty experiment id");
  m.date = experiment.string("date");
  checkDate(experiment, m.date);
  m.operator_name = experiment.string("operator", "");
  m.notes = experiment.string("notes", "");
  m.rig = readRig(root);
  m.material = readMaterial(root);
  m.files = readFiles(root);
  m.camera = readCamera(
      root, m.files.averaged_image.empty() || !m.files.frames.empty() || !m.files.video.empty());
  m.load_cell = readLoadCell(root);
  m.events = readEvents(root);
  m.analysis = readAnalysis(root);
  if (const auto record = root.optionalTable("record")) {
    m.record.embed_load_cell_file = record->boolean("embed_load_cell_file", true);
    m.record.embed_frames = record->boolean("embed_frames", true);
  }
  root.finish();
  checkConsistency(root, m);
  return m;
}

ExperimentManifest readManifest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}),
                   std::string("cannot read the manifest: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return parseManifest(text.str(), path);
}

}  // namespace graintwin::ingest
