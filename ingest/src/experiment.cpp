#include "graintwin/ingest/experiment.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "graintwin/core/discharge_analysis.h"
#include "graintwin/core/error.h"
#include "graintwin/core/sha256.h"
#include "graintwin/core/utc_time.h"
#include "graintwin/ingest/frames.h"
#include "graintwin/ingest/iso8601.h"
#include "graintwin/ingest/load_cell_signal.h"
#include "path_status.h"

#ifndef GRAINTWIN_VERSION
#define GRAINTWIN_VERSION "unknown"
#endif

namespace graintwin::ingest {

namespace fs = std::filesystem;

namespace {

std::string resolveInput(const std::string& dir, const std::string& relative,
                         const ExperimentManifest& m, const char* key) {
  const fs::path path = fs::path(dir) / relative;
  const InputLocation at{m.source, 0, 0, key};
  const fs::file_type type = pathType(path, at);
  if (type == fs::file_type::not_found) GT_INPUT_ERROR(at, "no such file: " + path.string());
  if (type != fs::file_type::regular)
    GT_INPUT_ERROR(at, "expected a regular file, found something else: " + path.string());
  return path.string();
}

InputFileRecord inputFile(const std::string& role, const std::string& dir,
                          const std::string& relative, bool embedded) {
  const fs::path path = fs::path(dir) / relative;
  const std::string sha = sha256File(path.string());
  std::error_code error;
  const auto size = fs::file_size(path, error);
  if (error)
    GT_INPUT_ERROR((InputLocation{path.string(), 0, 0, ""}),
                   "cannot read the file's size: " + error.message());
  return {role, relative, sha, static_cast<std::uint64_t>(size), embedded};
}

// The load-cell time of the gate opening given as events.gate_open_timestamp, in s after the
// first timestamp; refused, at the key and with the value as written, outside the recording.
double gateFromTimestamp(const ExperimentManifest& m, const LoadCellTable& table,
                         const TimeSeries& force) {
  const InputLocation at{m.source, 0, 0, "events.gate_open_timestamp"};
  const std::string& text = *m.events.gate_open_timestamp;
  if (table.time_unit.quantity != Quantity::timestamp)
    GT_INPUT_ERROR(at,
                   "the load-cell time column is not a timestamp; give events.gate_open_time_s");
  std::int64_t since_origin = 0;
  if (__builtin_sub_overflow(*parseIso8601Ns(text), table.timestamp_origin_ns, &since_origin))
    GT_INPUT_ERROR(at,
                   "the gate opening lies more than 292 years from the first load-cell timestamp");
  const double gate = double(since_origin) * 1e-9;
  const auto seconds = [](double t) {
    std::ostringstream s;
    s.precision(9);
    s << t << " s";
    return s.str();
  };
  if (gate < force.time.front())
    GT_INPUT_ERROR(at, "the gate opening '" + text +
                           "' lies outside the recording: " + seconds(force.time.front() - gate) +
                           " before the first load-cell timestamp");
  if (gate > force.time.back())
    GT_INPUT_ERROR(at, "the gate opening '" + text +
                           "' lies outside the recording: " + seconds(gate - force.time.back()) +
                           " after the last load-cell timestamp (the recording spans " +
                           seconds(force.time.back() - force.time.front()) + ")");
  return gate;
}

std::string columnLabel(const LoadCellTable& t, int column, const std::string& header) {
  return header.empty() ? "column " + std::to_string(column) : header;
}

void addScalar(ExperimentRecord& r, std::string key, double value, std::string unit,
               std::map<std::string, double> attributes = {}) {
  r.observables.push_back({std::move(key), value, std::move(unit), std::move(attributes)});
}

// The load cell: read, convert, and for a hopper the discharge observables.
void ingestLoadCell(ExperimentRecord& r, const std::string& dir) {
  const ExperimentManifest& m = r.manifest;
  const std::string csv_path = resolveInput(dir, m.files.load_cell_csv, m, "files.load_cell_csv");
  r.inputs.push_back(
      inputFile("load_cell_csv", dir, m.files.load_cell_csv, m.record.embed_load_cell_file));
  LoadCellTable table = readLoadCellCsv(csv_path, m.load_cell.csv);
  const ForceConversion conversion = forceConversion(table, m.load_cell, m.source);

  auto& lc = r.load_cell;
  lc.present = true;
  lc.file = m.files.load_cell_csv;
  lc.delimiter = table.dialect.delimiter == '\t' ? "tab" : std::string(1, table.dialect.delimiter);
  lc.decimal = std::string(1, table.dialect.decimal);
  lc.has_header = table.has_header;
  lc.header = table.header;
  lc.time_column = columnLabel(table, table.time_column, table.time_header);
  lc.reading_column = columnLabel(table, table.reading_column, table.reading_header);
  lc.time_unit = table.time_unit.symbol;
  lc.reading_unit = table.reading_unit.symbol;
  lc.force = convertToForce(table, conversion);
  lc.conversion = conversion.description;
  lc.repairs = table.repairs.describe();
  for (const auto& [kind, count] : table.repairs.counts()) lc.repair_counts[kind] = double(count);
  lc.time_raw = std::move(table.time_raw);
  lc.timestamp_ns = std::move(table.timestamp_ns);
  lc.reading_raw = std::move(table.reading_raw);
  if (table.time_unit.quantity == Quantity::timestamp) {
    r.events["timestamp_origin_unix_s"] = double(table.timestamp_origin_ns) * 1e-9;
    r.event_notes["timestamp_origin"] = "load-cell time 0 is the first timestamp";
  }

  if (m.rig.type != RigType::hopper) return;
  signals::DischargeSettings settings;
  settings.gravity = m.load_cell.gravity;
  settings.sample_interval = m.load_cell.sampling_rate > 0 ? 1.0 / m.load_cell.sampling_rate : 0.0;
  settings.drop_height = m.rig.drop_height;
  settings.onset = m.analysis.onset;
  settings.flow_fit_low = m.analysis.flow_fit_low;
  settings.flow_fit_high = m.analysis.flow_fit_high;
  settings.settle_window = m.analysis.settle_window;
  settings.gate_open_time = m.events.gate_open_time;
  if (m.events.gate_open_timestamp) settings.gate_open_time = gateFromTimestamp(m, table, lc.force);
  signals::DischargeResult d;
  try {
    d = signals::analyseDischarge(lc.force, settings);
  } catch (const InputError& e) {
    InputLocation at = e.location();
    at.file =
        at.key.rfind("load_cell", 0) == 0 || at.key.rfind("events", 0) == 0 ? m.source : csv_path;
    throw InputError(at, e.detail(), e.codeLocation());
  }
  r.events["gate_open_time_s"] = d.gate_open_time;
  r.event_notes["gate_open_source"] = d.gate_open_source;
  r.events["tare_offset_N"] = d.tare_offset;
  r.events["tare_window_start_s"] = d.tare_window_start;
  r.events["tare_window_end_s"] = d.tare_window_end;
  r.events["noise_sigma_N"] = d.arrival.noise_sigma;
  r.events["baseline_drift_N_s"] = d.arrival.baseline_drift;
  r.events["detection_threshold_N"] = d.arrival.threshold;
  if (d.arrival.found) {
    r.events["arrival_logger_time_s"] = d.arrival.time;
    r.events["arrival_uncertainty_s"] = d.arrival.uncertainty;
  }
  r.event_notes["time_origin"] =
      "t = 0 of force_time is the gate opening (" + d.gate_open_source + ")";
  SeriesObservable force_time{
      "force_time",
      d.force_time,
      {{"origin", "gate opening"}, {"tare", "subtracted"}},
      {{"sample_interval_s", d.sample_interval}, {"tare_offset_N", d.tare_offset}}};
  r.series.push_back(std::move(force_time));
  r.derived.push_back({"discharged_mass_time",
                       d.mass_time,
                       {{"definition",
                         "tared platform force / gravity; equals the mass that has left the hopper "
                         "during steady flow"}},
                       {{"gravity_m_s2", settings.gravity}}});
  if (d.arrival_valid)
    addScalar(r, "arrival_time_s", d.arrival_time, "s", {{"uncertainty", d.arrival_uncertainty}});
  if (d.mass_valid)
    addScalar(r, "discharged_mass_kg", d.discharged_mass, "kg",
              {{"stderr", d.discharged_mass_stderr},
               {"window_start_s", d.settle_window_start},
               {"window_end_s", d.settle_window_end}});
  if (d.discharge_time_valid)
    addScalar(r, "discharge_time_s", d.discharge_time, "s",
              {{"time_5_percent_s", d.time_5}, {"time_95_percent_s", d.time_95}});
  if (d.flow_valid)
    addScalar(r, "mass_flow_rate_kg_s", d.mass_flow_rate, "kg/s",
              {{"stderr", d.mass_flow_rate_stderr},
               {"fit_window_start_s", d.flow_fit_start},
               {"fit_window_end_s", d.flow_fit_end},
               {"fit_low_fraction", settings.flow_fit_low},
               {"fit_high_fraction", settings.flow_fit_high}});
  for (auto& w : d.warnings) r.warnings.push_back(std::move(w));
  if (m.rig.fill_mass > 0 && d.mass_valid && d.discharged_mass > m.rig.fill_mass * 1.02)
    r.warnings.push_back(
        "the discharged mass exceeds the filled mass (rig.fill.mass_kg) by more than 2 %");
}

// events.release_time_s and events.release_frame given together must name the same moment,
// to within half a frame period.
void checkReleaseAgrees(const ExperimentManifest& m, double stated, double frame_time) {
  const double tolerance = 0.5 / m.camera.fps;
  if (std::abs(stated - frame_time) <= tolerance) return;
  std::ostringstream s;
  s.precision(9);
  s << "events.release_time_s = " << stated
    << " s disagrees with events.release_frame = " << *m.events.release_frame << ", which is at "
    << frame_time << " s at " << m.camera.fps
    << " fps; give one of them, or both agreeing to within half a frame period (" << tolerance
    << " s)";
  GT_INPUT_ERROR((InputLocation{m.source, 0, 0, "events.release_time_s"}), s.str());
}

void numberFrames(FramesRecord& f, const FrameNumbering& n) {
  f.setNumbering(n);
  for (long long k : n.numbers) f.files.push_back(framePath(f.pattern, k));
}

// events.release_frame must be one of the frames present.
void checkReleaseFrame(const ExperimentManifest& m, const FramesRecord& f) {
  const long long k = *m.events.release_frame;
  if (std::binary_search(f.numbers.begin(), f.numbers.end(), k)) return;
  const bool missing = std::binary_search(f.missing.begin(), f.missing.end(), k);
  GT_INPUT_ERROR((InputLocation{m.source, 0, 0, "events.release_frame"}),
                 "release frame " + std::to_string(k) +
                     (missing ? " is declared missing (files.missing_frames)"
                              : " is not among the " + std::to_string(f.files.size()) +
                                    " frames from " + std::to_string(f.first_number) + " to " +
                                    std::to_string(f.numbers.back())));
}

// The empty rig beside the frames (<frames folder>/background.png, docs/twin.md), listed with
// its hash so that a twin of the record knows to look for it.
void addBackground(ExperimentRecord& r, const std::string& dir) {
  const fs::path rel = fs::path(r.frames.pattern).parent_path() / kBackgroundFileName;
  const fs::path path = fs::path(dir) / rel;
  if (pathType(path, InputLocation{path.string(), 0, 0, ""}) != fs::file_type::regular) return;
  r.inputs.push_back(inputFile("background", dir, rel.string(), false));
}

void ingestFrames(ExperimentRecord& r, const std::string& dir) {
  const ExperimentManifest& m = r.manifest;
  auto& f = r.frames;
  if (!m.files.video.empty()) {
    resolveInput(dir, m.files.video, m, "files.video");
    f.present = true;
    f.video = true;
    f.pattern = m.files.video;
    f.files = {m.files.video};
    const InputFileRecord video = inputFile("video", dir, m.files.video, false);
    f.sha256 = {video.sha256};
    r.inputs.push_back(video);
    return;
  }
  if (!m.files.averaged_image.empty()) {  // a drum's time average: referenced, not embedded
    resolveInput(dir, m.files.averaged_image, m, "files.averaged_image");
    r.inputs.push_back(inputFile("averaged_image", dir, m.files.averaged_image, false));
  }
  if (m.files.frames.empty()) {
    if (m.camera.present && m.files.averaged_image.empty())
      r.warnings.push_back("a camera is described but no frames or video are given");
    return;
  }
  f.present = true;
  f.pattern = m.files.frames;
  numberFrames(f, checkFrameNumbering(m, findFrameNumbers(dir, f.pattern, m.source), m.source));
  const std::string missing = missingFramesWarning(f.pattern, {f.first_number, {}, f.missing});
  if (!missing.empty()) r.warnings.push_back(missing);
  for (const auto& file : f.files) f.sha256.push_back(sha256File((fs::path(dir) / file).string()));
  f.pixels_embedded = m.record.embed_frames;
  // Embedding decodes and checks every frame when the record is written; without it the
  // record would otherwise vouch for frames nobody has decoded.
  if (!f.pixels_embedded) checkFrameImages(dir, f.files, m.camera.width_px, m.camera.height_px);
  addBackground(r, dir);
  if (m.events.release_frame) {
    checkReleaseFrame(m, f);
    r.events["release_frame"] = double(*m.events.release_frame);
    const double frame_time = double(*m.events.release_frame - f.first_number) / m.camera.fps;
    if (m.events.release_time)  // the stated time stands (it is finer than a frame)
      checkReleaseAgrees(m, *m.events.release_time, frame_time);
    else
      r.events["release_time_s"] = frame_time;
  }
}

// Refuses an impossible output before reading what may be gigabytes of input: an empty name,
// a missing folder, a folder, or a place where no file can be created.
void checkOutput(const std::string& output) {
  const InputLocation at{output, 0, 0, "-o"};
  if (output.empty()) GT_INPUT_ERROR(at, "expected an output file name, found an empty string");
  std::error_code error;
  const fs::path parent = fs::absolute(fs::path(output), error).parent_path();
  if (error) GT_INPUT_ERROR(at, "cannot make the output path absolute: " + error.message());
  if (pathType(parent, at) != fs::file_type::directory)
    GT_INPUT_ERROR(at, "the output folder " + parent.string() + " does not exist");
  if (pathType(output, at) == fs::file_type::directory)
    GT_INPUT_ERROR(at, "the output is a folder; give a file name");
  // The record is written beside the output and renamed onto it (AtomicFile): try the same.
  const std::string probe = output + ".probe." + std::to_string(::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0)
    GT_INPUT_ERROR(
        at, "cannot create the output file in " + parent.string() + ": " + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

// The output must not be one of the files the record is made from (-o DIR/manifest.toml).
void refuseOverwritingInput(const ExperimentRecord& r, const std::string& dir,
                            const std::string& output) {
  std::vector<std::string> inputs;
  for (const auto& input : r.inputs) inputs.push_back(input.path);
  if (!r.frames.video) inputs.insert(inputs.end(), r.frames.files.begin(), r.frames.files.end());
  for (const auto& input : inputs) {
    std::error_code error;  // set when the output does not exist: then it overwrites nothing
    if (fs::equivalent(output, fs::path(dir) / input, error))
      GT_INPUT_ERROR((InputLocation{output, 0, 0, "-o"}),
                     "the output is the input file " + (fs::path(dir) / input).string() +
                         " of the recording; give another file name");
  }
}

}  // namespace

std::string absoluteFolder(const std::string& dir) {
  std::error_code error;
  fs::path absolute = fs::weakly_canonical(fs::absolute(dir, error), error);
  if (error) absolute = fs::absolute(dir, error).lexically_normal();
  return error ? dir : absolute.string();
}

ExperimentRecord buildRecord(const std::string& dir) {
  if (dir.empty() || pathType(dir, InputLocation{dir, 0, 0, ""}) != fs::file_type::directory)
    GT_INPUT_ERROR((InputLocation{dir, 0, 0, ""}),
                   "not a directory (expected an experiment folder with " +
                       std::string(kManifestFileName) + ")");
  const std::string manifest_path = (fs::path(dir) / kManifestFileName).string();
  if (pathType(manifest_path, InputLocation{manifest_path, 0, 0, ""}) != fs::file_type::regular)
    GT_INPUT_ERROR((InputLocation{manifest_path, 0, 0, ""}),
                   "the experiment folder has no manifest");
  ExperimentRecord r;
  r.graintwin_version = GRAINTWIN_VERSION;
  r.created_utc = utcTimestampNow();
  r.source_directory = dir;
  r.source_directory_absolute = absoluteFolder(dir);
  r.manifest = readManifest(manifest_path);
  r.inputs.push_back(inputFile("manifest", dir, kManifestFileName, true));
  if (r.manifest.events.release_time) r.events["release_time_s"] = *r.manifest.events.release_time;
  if (!r.manifest.files.load_cell_csv.empty()) ingestLoadCell(r, dir);
  ingestFrames(r, dir);
  return r;
}

ExperimentRecord ingestExperiment(const std::string& dir, const std::string& output) {
  checkOutput(output);
  ExperimentRecord r = buildRecord(dir);
  refuseOverwritingInput(r, dir, output);
  writeRecord(r, dir, output);
  return r;
}

}  // namespace graintwin::ingest
