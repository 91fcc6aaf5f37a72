#include "graintwin/ingest/record.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>

#include "frame_pixels.h"
#include "graintwin/core/atomic_file.h"
#include "graintwin/core/error.h"
#include "h5.h"

namespace graintwin::ingest {

namespace fs = std::filesystem;

namespace {

const char* kTimestampUnit = "ns since 1970-01-01T00:00:00Z";

void writeSeries(hid_t parent, const SeriesObservable& s) {
  h5::Id group = h5::createGroup(parent, s.key);
  h5::writeAttr(group, "kind", std::string("time_series"));
  h5::writeDoubles(group, "time", s.series.time, "s");
  h5::writeDoubles(group, "value", s.series.value, s.series.unit);
  for (const auto& [k, v] : s.text_attributes) h5::writeAttr(group, k, v);
  for (const auto& [k, v] : s.number_attributes) h5::writeAttr(group, k, v);
}

void writeScalarObservable(hid_t parent, const ScalarObservable& o) {
  h5::writeScalar(parent, o.key, o.value, o.unit);
  h5::Id set(H5Dopen2(parent, o.key.c_str(), H5P_DEFAULT), H5Dclose);
  for (const auto& [k, v] : o.attributes) h5::writeAttr(set, k, v);
}

void writeEmbeddedFile(hid_t parent, const std::string& name, const std::string& path) {
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file)
    GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}),
                   std::string("cannot read: ") + std::strerror(errno));
  h5::ByteWriter writer(parent, name);
  std::vector<char> block(4 << 20);
  size_t n;
  while ((n = std::fread(block.data(), 1, block.size(), file.get())) > 0)
    writer.append(block.data(), n);
  if (std::ferror(file.get())) GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}), "read error");
}

// `dir` relative to the folder of the record at `path` ("" when it cannot be made relative).
std::string folderFromRecord(const std::string& dir, const std::string& path) {
  std::error_code error;
  const fs::path folder = fs::weakly_canonical(fs::absolute(dir), error);
  if (error) return "";
  const fs::path record_dir = fs::weakly_canonical(fs::absolute(path), error).parent_path();
  if (error) return "";
  const fs::path relative = folder.lexically_relative(record_dir);
  return relative.empty() ? "" : relative.string();
}

void writeHeader(hid_t file, const ExperimentRecord& r, const std::string& path) {
  h5::writeAttr(file, "schema", std::string(kRecordSchema));
  h5::writeAttr(file, "schema_version", static_cast<long long>(r.schema_version));
  h5::writeAttr(file, "kind", std::string("experiment"));
  h5::writeAttr(file, "graintwin_version", r.graintwin_version);
  h5::writeAttr(file, "created_utc", r.created_utc);
  h5::writeString(file, "manifest", r.manifest.text);
  {
    h5::Id set(H5Dopen2(file, "manifest", H5P_DEFAULT), H5Dclose);
    h5::writeAttr(set, "source", r.manifest.source);
    h5::writeAttr(set, "format", std::string("TOML, verbatim; schema in docs/manifest.md"));
  }
  const auto& m = r.manifest;
  h5::Id experiment = h5::createGroup(file, "experiment");
  h5::writeAttr(experiment, "id", m.id);
  h5::writeAttr(experiment, "date", m.date);
  h5::writeAttr(experiment, "operator", m.operator_name);
  h5::writeAttr(experiment, "notes", m.notes);
  h5::writeAttr(experiment, "source_directory", r.source_directory);
  h5::writeAttr(experiment, "source_directory_absolute", r.source_directory_absolute);
  h5::writeAttr(experiment, "source_directory_from_record",
                folderFromRecord(r.source_directory_absolute.empty() ? r.source_directory
                                                                     : r.source_directory_absolute,
                                 path));

  h5::Id rig = h5::createGroup(file, "rig");
  h5::writeAttr(rig, "type", rigTypeName(m.rig.type));
  if (!m.rig.name.empty()) h5::writeAttr(rig, "name", m.rig.name);
  if (!m.rig.release.empty()) h5::writeAttr(rig, "release", m.rig.release);
  if (!m.rig.base.empty()) h5::writeAttr(rig, "base", m.rig.base);
  if (!m.rig.surface.empty()) h5::writeAttr(rig, "surface", m.rig.surface);
  // "tube.inner_diameter_mm" -> /rig/tube/inner_diameter_mm, as the manifest's sub-tables.
  std::map<std::string, h5::Id> tables;
  for (const auto& p : m.rig.parameters) {
    const size_t dot = p.key.find('.');
    const std::string table = p.key.substr(0, dot), key = p.key.substr(dot + 1);
    auto it = tables.find(table);
    if (it == tables.end()) it = tables.emplace(table, h5::createGroup(rig, table)).first;
    h5::writeScalar(it->second, key, p.value, p.unit);
  }

  h5::Id material = h5::createGroup(file, "material");
  h5::writeAttr(material, "name", m.material.name);
  if (!m.material.material_file.empty())
    h5::writeAttr(material, "material_file", m.material.material_file);
  h5::writeScalar(material, "moisture_wb_percent", m.material.moisture_wb * 100.0, "%");
  if (m.material.top_size > 0)
    h5::writeScalar(material, "top_size_mm", m.material.top_size * 1e3, "mm");

  if (m.camera.present) {
    h5::Id camera = h5::createGroup(file, "camera");
    h5::writeScalar(camera, "fps", m.camera.fps, "1/s");
    h5::writeScalar(camera, "width_px", m.camera.width_px, "px");
    h5::writeScalar(camera, "height_px", m.camera.height_px, "px");
    if (m.camera.scale.m_per_px > 0)
      h5::writeScalar(camera, "mm_per_px", m.camera.scale.m_per_px * 1e3, "mm/px");
    h5::writeAttr(
        camera, "scale_source",
        m.camera.scale.reference.empty() ? std::string("manifest") : m.camera.scale.reference);
    if (m.camera.has_roi) {
      const double roi[4] = {double(m.camera.roi_px[0]), double(m.camera.roi_px[1]),
                             double(m.camera.roi_px[2]), double(m.camera.roi_px[3])};
      h5::writeDoubles(camera, "roi_px", roi, "px");
    }
  }
}

void writeLoadCell(hid_t file, const ExperimentRecord& r, const std::string& dir) {
  const auto& lc = r.load_cell;
  h5::Id raw_root = h5::createGroup(file, "raw");
  h5::Id raw = h5::createGroup(raw_root, "load_cell");
  h5::writeAttr(raw, "file", lc.file);
  h5::writeAttr(raw, "delimiter", lc.delimiter);
  h5::writeAttr(raw, "decimal", lc.decimal);
  h5::writeAttr(raw, "has_header", static_cast<long long>(lc.has_header));
  h5::writeAttr(raw, "time_column", lc.time_column);
  h5::writeAttr(raw, "reading_column", lc.reading_column);
  h5::writeStrings(raw, "header", lc.header);
  if (!lc.timestamp_ns.empty() || lc.time_unit == "iso8601") {
    h5::writeInt64s(raw, "time", lc.timestamp_ns, kTimestampUnit);
  } else {
    h5::writeDoubles(raw, "time", lc.time_raw, lc.time_unit);
  }
  h5::writeDoubles(raw, "reading", lc.reading_raw, lc.reading_unit);
  for (const auto& input : r.inputs) {
    if (input.role != "load_cell_csv" || !input.embedded) continue;
    writeEmbeddedFile(raw, "file_bytes", (std::filesystem::path(dir) / input.path).string());
    h5::Id set(H5Dopen2(raw, "file_bytes", H5P_DEFAULT), H5Dclose);
    h5::writeAttr(set, "sha256", input.sha256);
    h5::writeAttr(set, "path", input.path);
  }
  h5::Id signals = h5::createGroup(file, "signals");
  SeriesObservable force{
      "platform_force", lc.force, {{"origin", "logger clock"}, {"conversion", lc.conversion}}, {}};
  writeSeries(signals, force);
}

void writeFrames(hid_t file, const ExperimentRecord& r, const std::string& dir) {
  const auto& f = r.frames;
  h5::Id frames = h5::createGroup(file, "frames");
  h5::writeAttr(frames, "kind", std::string(f.video ? "video" : "images"));
  h5::writeAttr(frames, "pattern", f.pattern);
  h5::writeAttr(frames, "count", static_cast<long long>(f.files.size()));
  h5::writeStrings(frames, "files", f.files);
  h5::writeStrings(frames, "sha256", f.sha256);
  if (!f.video) {
    h5::writeAttr(frames, "first_number", f.first_number);
    const std::vector<std::int64_t> numbers(f.numbers.begin(), f.numbers.end());
    const std::vector<std::int64_t> missing(f.missing.begin(), f.missing.end());
    h5::writeInt64s(frames, "numbers", numbers, "-");
    h5::writeInt64s(frames, "missing", missing, "-");
  }
  if (f.pixels_embedded)
    writeFramePixels(frames, "pixels", dir, f.files, r.manifest.camera.width_px,
                     r.manifest.camera.height_px);
}

void writeProvenance(hid_t file, const ExperimentRecord& r) {
  h5::Id provenance = h5::createGroup(file, "provenance");
  h5::writeAttr(provenance, "graintwin_version", r.graintwin_version);
  h5::writeAttr(provenance, "created_utc", r.created_utc);
  h5::writeAttr(provenance, "hdf5_version",
                std::to_string(H5_VERS_MAJOR) + "." + std::to_string(H5_VERS_MINOR) + "." +
                    std::to_string(H5_VERS_RELEASE));
  std::vector<std::string> role, path, sha;
  std::vector<std::int64_t> size, embedded;
  for (const auto& i : r.inputs) {
    role.push_back(i.role);
    path.push_back(i.path);
    sha.push_back(i.sha256);
    size.push_back(static_cast<std::int64_t>(i.size));
    embedded.push_back(i.embedded);
  }
  h5::Id inputs = h5::createGroup(provenance, "inputs");
  h5::writeStrings(inputs, "role", role);
  h5::writeStrings(inputs, "path", path);
  h5::writeStrings(inputs, "sha256", sha);
  h5::writeInt64s(inputs, "size_bytes", size, "bytes");
  h5::writeInt64s(inputs, "embedded", embedded, "");
}

std::string number(double v, int precision = 6) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

}  // namespace

const ScalarObservable* ExperimentRecord::observable(const std::string& key) const {
  for (const auto& o : observables)
    if (o.key == key) return &o;
  return nullptr;
}

void FramesRecord::setNumbering(const FrameNumbering& n) {
  first_number = n.first;
  numbers = n.numbers;
  missing = n.missing;
}

const SeriesObservable* ExperimentRecord::seriesObservable(const std::string& key) const {
  for (const auto& s : series)
    if (s.key == key) return &s;
  return nullptr;
}

void writeRecord(const ExperimentRecord& r, const std::string& dir, const std::string& path) {
  AtomicFile out(path);
  {
    h5::Id file = h5::createFile(out.tempPath());
    writeHeader(file, r, path);
    if (r.load_cell.present) writeLoadCell(file, r, dir);
    if (r.frames.present) writeFrames(file, r, dir);
    h5::Id observables = h5::createGroup(file, "observables");
    h5::writeAttr(observables, "layout",
                  std::string("scalars: scalar dataset + 'unit'; time series: group with 1-D "
                              "'time' (s) and 'value'"));
    for (const auto& o : r.observables) writeScalarObservable(observables, o);
    for (const auto& s : r.series) writeSeries(observables, s);
    h5::Id derived = h5::createGroup(file, "derived");
    for (const auto& s : r.derived) writeSeries(derived, s);
    h5::Id events = h5::createGroup(file, "events");
    for (const auto& [k, v] : r.events) h5::writeAttr(events, k, v);
    for (const auto& [k, v] : r.event_notes) h5::writeAttr(events, k, v);
    h5::Id quality = h5::createGroup(file, "quality");
    h5::writeStrings(quality, "repairs", r.load_cell.repairs);
    h5::writeStrings(quality, "warnings", r.warnings);
    for (const auto& [kind, count] : r.load_cell.repair_counts)
      h5::writeAttr(quality, "repairs_" + kind, count);
    writeProvenance(file, r);
    quality.reset();
    events.reset();
    derived.reset();
    observables.reset();
    h5::closeFile(file, out.tempPath());
  }
  out.commit();
}

// ---- reading ---------------------------------------------------------------------------------

namespace {

SeriesObservable readSeries(hid_t parent, const std::string& key, const std::string& where) {
  h5::Id group = h5::openChildGroup(parent, key, where);
  SeriesObservable s;
  s.key = key;
  s.series.name = key;
  const std::string at = where + "/" + key;
  s.series.time = h5::readDoubles(group, "time", at);
  s.series.value = h5::readDoubles(group, "value", at);
  // Readers index value by time's indices (describeRecord reads value[0]).
  if (s.series.value.size() != s.series.time.size())
    GT_INPUT_ERROR((InputLocation{"", 0, 0, at + "/value"}),
                   "expected as many values as times (" + std::to_string(s.series.time.size()) +
                       " in " + at + "/time), found " + std::to_string(s.series.value.size()) +
                       " (damaged or not written by graintwin)");
  h5::Id value = h5::openDataset(group, "value", at);
  s.series.unit = h5::readStringAttr(value, "unit", at + "/value");
  return s;
}

ScalarObservable readScalarObservable(hid_t parent, const std::string& key,
                                      const std::string& where) {
  ScalarObservable o;
  o.key = key;
  o.value = h5::readScalar(parent, key, where);
  h5::Id set = h5::openDataset(parent, key, where);
  o.unit = h5::readStringAttr(set, "unit", where + "/" + key);
  const int count = H5Aget_num_attrs(set);
  for (int i = 0; i < count; ++i) {
    h5::Id attr = h5::openAttrByIndex(set, hsize_t(i), where + "/" + key);
    char name[256] = {0};
    H5Aget_name(attr, sizeof name, name);
    h5::Id type(H5Aget_type(attr), H5Tclose);
    if (H5Tget_class(type) == H5T_FLOAT) o.attributes[name] = h5::readDoubleAttr(set, name, key);
  }
  return o;
}

h5::Id openRecord(const std::string& path) {
  h5::Id file = h5::openFile(path);
  const InputLocation at{path, 0, 0, "/schema"};
  if (!h5::hasAttr(file, "schema") || h5::readStringAttr(file, "schema", "/") != kRecordSchema)
    GT_INPUT_ERROR(at,
                   std::string("not a graintwin experiment record (no root attribute schema = '") +
                       kRecordSchema + "')");
  if (!h5::hasAttr(file, "schema_version"))
    GT_INPUT_ERROR((InputLocation{path, 0, 0, "/schema_version"}),
                   "the record has no schema_version");
  const long long version = h5::readIntAttr(file, "schema_version", "/");
  if (version != kRecordSchemaVersion)
    GT_INPUT_ERROR((InputLocation{path, 0, 0, "/schema_version"}),
                   "record schema version " + std::to_string(version) +
                       " is not supported; this graintwin reads version " +
                       std::to_string(kRecordSchemaVersion));
  return file;
}

}  // namespace

namespace {

void readLoadCell(hid_t file, const std::string& path, ExperimentRecord& r) {
  if (!h5::exists(file, "raw/load_cell")) return;
  auto& lc = r.load_cell;
  lc.present = true;
  h5::Id raw = h5::openGroup(file, "raw/load_cell", path);
  const std::string at = "/raw/load_cell";
  lc.file = h5::readStringAttr(raw, "file", at);
  lc.delimiter = h5::readStringAttr(raw, "delimiter", at);
  lc.decimal = h5::readStringAttr(raw, "decimal", at);
  lc.has_header = h5::readIntAttr(raw, "has_header", at) != 0;
  lc.time_column = h5::readStringAttr(raw, "time_column", at);
  lc.reading_column = h5::readStringAttr(raw, "reading_column", at);
  lc.header = h5::readStrings(raw, "header", at);
  h5::Id time = h5::openDataset(raw, "time", at);
  lc.time_unit = h5::readStringAttr(time, "unit", at + "/time");
  if (lc.time_unit == kTimestampUnit) {
    lc.time_unit = "iso8601";
    lc.timestamp_ns = h5::readInt64s(raw, "time", at);
  } else {
    lc.time_raw = h5::readDoubles(raw, "time", at);
  }
  h5::Id reading = h5::openDataset(raw, "reading", at);
  lc.reading_unit = h5::readStringAttr(reading, "unit", at + "/reading");
  lc.reading_raw = h5::readDoubles(raw, "reading", at);
  const size_t times = lc.timestamp_ns.size() + lc.time_raw.size();
  if (times != lc.reading_raw.size())
    GT_INPUT_ERROR((InputLocation{"", 0, 0, at + "/reading"}),
                   "expected one reading per time (" + std::to_string(times) + " in " + at +
                       "/time), found " + std::to_string(lc.reading_raw.size()) +
                       " (damaged or not written by graintwin)");
  h5::Id signals = h5::openGroup(file, "signals", path);
  lc.force = readSeries(signals, "platform_force", "/signals").series;
  h5::Id force = h5::openChildGroup(signals, "platform_force", "/signals");
  lc.conversion = h5::readStringAttr(force, "conversion", "/signals/platform_force");
}

// The frame numbers of an image sequence, from its file names and the manifest (so records
// written before /frames/numbers existed read alike). InputError for a name the pattern does
// not give (a damaged record) or numbering the manifest refuses.
FrameNumbering numberingOf(const ExperimentRecord& r, const std::string& path) {
  std::vector<long long> found;
  for (const auto& file : r.frames.files) {
    const auto number = frameNumberOf(r.frames.pattern, file);
    if (!number)
      GT_INPUT_ERROR((InputLocation{path, 0, 0, "/frames/files"}),
                     "'" + file + "' is not a file name of the pattern " + r.frames.pattern +
                         " (damaged record)");
    found.push_back(*number);
  }
  std::sort(found.begin(), found.end());
  return checkFrameNumbering(r.manifest, found, path + ":/manifest");
}

void readFrames(hid_t file, const std::string& path, ExperimentRecord& r) {
  if (!h5::exists(file, "frames")) return;
  auto& f = r.frames;
  f.present = true;
  h5::Id frames = h5::openGroup(file, "frames", path);
  f.video = h5::readStringAttr(frames, "kind", "/frames") == "video";
  f.pattern = h5::readStringAttr(frames, "pattern", "/frames");
  f.files = h5::readStrings(frames, "files", "/frames");
  f.sha256 = h5::readStrings(frames, "sha256", "/frames");
  f.pixels_embedded = h5::exists(frames, "pixels");
  if (f.pixels_embedded)
    for (hsize_t d : h5::shape(frames, "pixels", "/frames")) f.pixel_shape.push_back(d);
  if (!f.video) f.setNumbering(numberingOf(r, path));
}

void readObservables(hid_t file, const std::string& path, ExperimentRecord& r) {
  h5::Id observables = h5::openGroup(file, "observables", path);
  for (const auto& key : h5::children(observables)) {
    if (h5::isGroup(observables, key))
      r.series.push_back(readSeries(observables, key, "/observables"));
    else
      r.observables.push_back(readScalarObservable(observables, key, "/observables"));
  }
  h5::Id derived = h5::openGroup(file, "derived", path);
  for (const auto& key : h5::children(derived))
    r.derived.push_back(readSeries(derived, key, "/derived"));
}

void readEvents(hid_t file, const std::string& path, ExperimentRecord& r) {
  h5::Id events = h5::openGroup(file, "events", path);
  const int count = H5Aget_num_attrs(events);
  for (int i = 0; i < count; ++i) {
    h5::Id attr = h5::openAttrByIndex(events, hsize_t(i), "/events");
    char name[256] = {0};
    H5Aget_name(attr, sizeof name, name);
    h5::Id type(H5Aget_type(attr), H5Tclose);
    if (H5Tget_class(type) == H5T_STRING)
      r.event_notes[name] = h5::readStringAttr(events, name, "/events");
    else
      r.events[name] = h5::readDoubleAttr(events, name, "/events");
  }
}

void readQualityAndInputs(hid_t file, const std::string& path, ExperimentRecord& r) {
  h5::Id quality = h5::openGroup(file, "quality", path);
  r.load_cell.repairs = h5::readStrings(quality, "repairs", "/quality");
  r.warnings = h5::readStrings(quality, "warnings", "/quality");
  h5::Id inputs = h5::openGroup(file, "provenance/inputs", path);
  const auto role = h5::readStrings(inputs, "role", "/provenance/inputs");
  const auto in_path = h5::readStrings(inputs, "path", "/provenance/inputs");
  const auto sha = h5::readStrings(inputs, "sha256", "/provenance/inputs");
  const auto size = h5::readInt64s(inputs, "size_bytes", "/provenance/inputs");
  const auto embedded = h5::readInt64s(inputs, "embedded", "/provenance/inputs");
  if (in_path.size() != role.size() || sha.size() != role.size() || size.size() != role.size() ||
      embedded.size() != role.size())
    GT_INPUT_ERROR((InputLocation{path, 0, 0, "/provenance/inputs"}),
                   "the input lists differ in length");
  for (size_t i = 0; i < role.size(); ++i)
    r.inputs.push_back(
        {role[i], in_path[i], sha[i], static_cast<std::uint64_t>(size[i]), embedded[i] != 0});
}

}  // namespace

namespace {

ExperimentRecord readRecordUnlocated(const std::string& path) {
  h5::Id file = openRecord(path);
  ExperimentRecord r;
  r.schema_version = static_cast<int>(h5::readIntAttr(file, "schema_version", "/"));
  r.graintwin_version = h5::readStringAttr(file, "graintwin_version", "/");
  r.created_utc = h5::readStringAttr(file, "created_utc", "/");
  {
    h5::Id set(H5Dopen2(file, "manifest", H5P_DEFAULT), H5Dclose);
    const std::string source =
        set.get() >= 0 ? h5::readStringAttr(set, "source", "/manifest") : path;
    r.manifest = parseManifest(h5::readString(file, "manifest", ""), path + ":/manifest");
    r.manifest.source = source;
  }
  {
    h5::Id experiment = h5::openGroup(file, "experiment", path);
    r.source_directory = h5::readStringAttr(experiment, "source_directory", "/experiment");
    for (auto [name, field] :
         {std::pair{"source_directory_absolute", &r.source_directory_absolute},
          std::pair{"source_directory_from_record", &r.source_directory_from_record}})
      if (h5::hasAttr(experiment, name))
        *field = h5::readStringAttr(experiment, name, "/experiment");
  }
  readLoadCell(file, path, r);
  readFrames(file, path, r);
  readObservables(file, path, r);
  readEvents(file, path, r);
  readQualityAndInputs(file, path, r);
  return r;
}

// Runs `read` on the file `path`, adding `path` to the InputErrors of the HDF5 layer, which
// knows the object path but not the file.
template <typename Read>
auto locatedIn(const std::string& path, Read&& read) {
  try {
    return read();
  } catch (const InputError& e) {
    if (!e.location().file.empty()) throw;
    InputLocation at = e.location();
    at.file = path;
    throw InputError(at, e.detail(), e.codeLocation());
  }
}

}  // namespace

ExperimentRecord readRecord(const std::string& path) {
  return locatedIn(path, [&] { return readRecordUnlocated(path); });
}

namespace {

std::string readEmbeddedLoadCellFileUnlocated(const std::string& path) {
  h5::Id file = openRecord(path);
  h5::Id raw = h5::openGroup(file, "raw/load_cell", path);
  if (!h5::exists(raw, "file_bytes"))
    GT_INPUT_ERROR((InputLocation{path, 0, 0, "/raw/load_cell/file_bytes"}),
                   "the load-cell file is not embedded");
  return h5::readBytes(raw, "file_bytes", "/raw/load_cell");
}

void checkEmbeddedPixels(const ExperimentRecord& r, const std::string& path) {
  h5::Id file = openRecord(path);
  h5::Id frames = h5::openGroup(file, "frames", path);
  checkFramePixelsDataset(frames, "pixels", r.frames.files.size(), r.manifest.camera.width_px,
                          r.manifest.camera.height_px);
}

std::vector<std::uint8_t> readEmbeddedFrameUnlocated(const std::string& path, size_t index) {
  h5::Id file = openRecord(path);
  h5::Id frames = h5::openGroup(file, "frames", path);
  if (!h5::exists(frames, "pixels"))
    GT_INPUT_ERROR((InputLocation{path, 0, 0, "/frames/pixels"}), "the frames are not embedded");
  return readFramePixels(frames, "pixels", index);
}

}  // namespace

FrameNumbering checkRecordFrames(const ExperimentRecord& r, const std::string& path) {
  return locatedIn(path, [&] {
    FrameNumbering n = numberingOf(r, path);
    if (r.frames.pixels_embedded) checkEmbeddedPixels(r, path);
    return n;
  });
}

std::string readEmbeddedLoadCellFile(const std::string& path) {
  return locatedIn(path, [&] { return readEmbeddedLoadCellFileUnlocated(path); });
}

std::vector<std::uint8_t> readEmbeddedFrame(const std::string& path, size_t index) {
  return locatedIn(path, [&] { return readEmbeddedFrameUnlocated(path, index); });
}

std::string describeRecord(const ExperimentRecord& r) {
  std::ostringstream s;
  const auto& m = r.manifest;
  s << "graintwin experiment record, schema " << kRecordSchema << " version " << r.schema_version
    << "\n";
  s << "experiment  " << m.id << "  date " << m.date;
  if (!m.operator_name.empty()) s << "  operator " << m.operator_name;
  s << "\n";
  if (!m.notes.empty()) s << "notes       " << m.notes << "\n";
  s << "rig         " << rigTypeName(m.rig.type);
  if (!m.rig.name.empty()) s << " '" << m.rig.name << "'";
  if (!m.rig.release.empty()) s << "  release=" << m.rig.release;
  if (!m.rig.base.empty()) s << "  base=" << m.rig.base;
  for (const auto& p : m.rig.parameters) s << "  " << p.key << "=" << number(p.value);
  s << "\n";
  s << "material    " << m.material.name << ", moisture " << number(m.material.moisture_wb * 100)
    << " % wb";
  if (m.material.top_size > 0) s << ", top size " << number(m.material.top_size * 1e3) << " mm";
  s << "\n";
  if (m.camera.present)
    s << "camera      " << number(m.camera.fps) << " fps, " << m.camera.width_px << " x "
      << m.camera.height_px << " px"
      << (m.camera.scale.m_per_px > 0 ? ", " + number(m.camera.scale.m_per_px * 1e3) + " mm/px"
                                      : ", scale from " + m.camera.scale.reference)
      << "\n";
  s << "signals\n";
  if (r.load_cell.present) {
    const auto& lc = r.load_cell;
    const size_t rows = lc.reading_raw.size();
    s << "  raw load cell  " << lc.file << ": " << rows << " rows, time '" << lc.time_column
      << "' [" << lc.time_unit << "], reading '" << lc.reading_column << "' [" << lc.reading_unit
      << "], delimiter " << lc.delimiter << ", decimal '" << lc.decimal << "'\n";
    const auto& f = lc.force;
    if (f.size() >= 2) {
      double lo = f.value[0], hi = f.value[0];
      for (double v : f.value) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      const double rate = double(f.size() - 1) / (f.time.back() - f.time.front());
      s << "  platform_force " << f.size() << " samples, t " << number(f.time.front()) << " .. "
        << number(f.time.back()) << " s, " << number(rate) << " Hz, " << number(lo) << " .. "
        << number(hi) << " N\n";
      s << "                 " << lc.conversion << "\n";
    }
  }
  for (const auto& series : r.series) {
    const auto& t = series.series;
    if (t.size() < 2) continue;
    double lo = t.value[0], hi = t.value[0];
    for (double v : t.value) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    s << "  " << series.key << "  " << t.size() << " samples, t " << number(t.time.front())
      << " .. " << number(t.time.back()) << " s, "
      << number(double(t.size() - 1) / (t.time.back() - t.time.front())) << " Hz, " << number(lo)
      << " .. " << number(hi) << " " << t.unit << "\n";
  }
  if (r.frames.present)
    s << "  frames         " << r.frames.files.size()
      << (r.frames.video ? " video file" : " images") << " (" << r.frames.pattern << ")"
      << (r.frames.pixels_embedded ? ", pixels embedded" : ", referenced by SHA-256")
      << (r.frames.missing.empty()
              ? ""
              : ", " + std::to_string(r.frames.missing.size()) + " declared missing")
      << "\n";
  s << "events\n";
  for (const auto& [k, v] : r.events) s << "  " << k << " = " << number(v, 9) << "\n";
  for (const auto& [k, v] : r.event_notes) s << "  " << k << ": " << v << "\n";
  s << "observables\n";
  for (const auto& o : r.observables) {
    s << "  " << o.key << " = " << number(o.value, 7) << " " << o.unit;
    for (const auto& [k, v] : o.attributes) s << "  " << k << "=" << number(v);
    s << "\n";
  }
  if (!r.load_cell.repairs.empty()) {
    s << "repairs (" << r.load_cell.repairs.size() << " listed)\n";
    for (const auto& line : r.load_cell.repairs) s << "  " << line << "\n";
  }
  if (!r.warnings.empty()) {
    s << "warnings\n";
    for (const auto& w : r.warnings) s << "  " << w << "\n";
  }
  s << "provenance  graintwin " << r.graintwin_version << ", ingested " << r.created_utc << "\n";
  for (const auto& i : r.inputs)
    s << "  " << i.role << "  " << i.path << "  " << i.size << " bytes  sha256 " << i.sha256
      << (i.embedded ? "  (embedded)" : "") << "\n";
  return s.str();
}

}  // namespace graintwin::ingest

namespace graintwin::ingest {

namespace {

// The schema attributes of a graintwin file: on the root, or on /metadata (simulation results).
struct FileSchema {
  std::string schema;     // e.g. "graintwin.simulation-result"
  long long version = 0;  // schema_version
  std::string created;    // created_utc, if present
  std::string writer;     // graintwin_version, if present
};

std::optional<FileSchema> schemaOf(hid_t object, const std::string& where) {
  if (!h5::hasAttr(object, "schema") || !h5::hasAttr(object, "schema_version")) return std::nullopt;
  FileSchema s;
  s.schema = h5::readStringAttr(object, "schema", where);
  s.version = h5::readIntAttr(object, "schema_version", where);
  if (h5::hasAttr(object, "created_utc"))
    s.created = h5::readStringAttr(object, "created_utc", where);
  if (h5::hasAttr(object, "graintwin_version"))
    s.writer = h5::readStringAttr(object, "graintwin_version", where);
  return s;
}

// One line per /observables entry: scalars with unit and attributes, series with their extent.
void describeObservablesGroup(hid_t file, std::ostringstream& out) {
  if (!h5::exists(file, "observables")) {
    out << "observables  none\n";
    return;
  }
  h5::Id group = h5::openChildGroup(file, "observables", "");
  if (h5::children(group).empty()) {
    out << "observables  none\n";
    return;
  }
  out << "observables\n";
  for (const auto& key : h5::children(group)) {
    if (!h5::isGroup(group, key)) {
      const ScalarObservable o = readScalarObservable(group, key, "/observables");
      out << "  " << key << " = " << number(o.value, 7) << " " << o.unit;
      for (const auto& [k, v] : o.attributes) out << "  " << k << "=" << number(v);
      out << "\n";
      continue;
    }
    h5::Id series = h5::openChildGroup(group, key, "/observables");
    out << "  " << key << " (group:";
    for (const auto& name : h5::children(series)) {
      out << " " << name;
      if (!h5::isGroup(series, name)) {
        const auto dims = h5::shape(series, name, "/observables/" + key);
        out << "[";
        for (size_t i = 0; i < dims.size(); ++i) out << (i ? "x" : "") << dims[i];
        out << "]";
      }
    }
    out << ")\n";
  }
}

std::string inspectFileUnlocated(const std::string& path) {
  std::optional<FileSchema> schema;
  {
    h5::Id file = h5::openFile(path);
    schema = schemaOf(file, "/");
    if (!schema && h5::exists(file, "metadata")) {
      h5::Id metadata = h5::openChildGroup(file, "metadata", "");
      schema = schemaOf(metadata, "/metadata");
    }
    if (!schema)
      GT_INPUT_ERROR((InputLocation{path, 0, 0, "/schema"}),
                     "not a graintwin file: no schema and schema_version attributes on / or "
                     "/metadata");
    if (schema->schema != kRecordSchema) {
      std::ostringstream out;
      out << "graintwin file, schema " << schema->schema << " version " << schema->version << "\n";
      if (!schema->writer.empty() || !schema->created.empty())
        out << "written by graintwin " << schema->writer << ", " << schema->created << "\n";
      out << "groups     ";
      for (const auto& name : h5::children(file)) out << " " << name;
      out << "\n";
      describeObservablesGroup(file, out);
      return out.str();
    }
  }
  return describeRecord(readRecord(path));
}

}  // namespace

std::string inspectFile(const std::string& path) {
  return locatedIn(path, [&] { return inspectFileUnlocated(path); });
}

}  // namespace graintwin::ingest
