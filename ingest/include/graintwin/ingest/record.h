// The HDF5 experiment record (schema in docs/record-schema.md): the manifest verbatim, raw
// signals as given, converted signals in SI, derived observables under /observables with the
// keys of observables.md (the layout simulation results use too), frames or references with
// hashes, provenance. Written to a temporary file and renamed.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "graintwin/core/time_series.h"
#include "graintwin/ingest/frames.h"
#include "graintwin/ingest/manifest.h"

namespace graintwin::ingest {

inline constexpr const char* kRecordSchema = "graintwin.experiment-record";
inline constexpr int kRecordSchemaVersion = 1;

// A scalar observable: /observables/<key>, a scalar dataset with a "unit" attribute and
// optional numeric attributes (uncertainty, fit window ...).
struct ScalarObservable {
  std::string key;                           // observables.md key, e.g. "arrival_time_s"
  double value = 0;                          // in the unit the key names
  std::string unit;                          // "s", "kg", "kg/s", "deg", "mm", "-"
  std::map<std::string, double> attributes;  // e.g. {"uncertainty": 0.0005}
};

// A time series observable or signal: a group with 1-D datasets "time" and "value".
struct SeriesObservable {
  std::string key;                                     // e.g. "force_time"
  TimeSeries series;                                   // time in s, value in series.unit
  std::map<std::string, std::string> text_attributes;  // e.g. {"origin": "gate opening"}
  std::map<std::string, double> number_attributes;     // e.g. {"sample_interval_s": 0.001}
};

struct InputFileRecord {
  std::string role;        // "manifest", "load_cell_csv", "frame", "video"
  std::string path;        // as found, relative to the experiment folder
  std::string sha256;      // hex digest of the bytes
  std::uint64_t size = 0;  // bytes
  bool embedded = false;   // bytes stored in the record
};

struct LoadCellRecord {
  bool present = false;
  std::string file;                // CSV path relative to the experiment folder
  std::string delimiter, decimal;  // as used ("," ";" "tab"; "." ",")
  bool has_header = false;
  std::vector<std::string> header;              // header cells as written
  std::string time_column, reading_column;      // header cells (or "column N")
  std::string time_unit, reading_unit;          // unit symbols as given
  std::vector<double> time_raw;                 // as written, time_unit; empty for timestamps
  std::vector<std::int64_t> timestamp_ns;       // ns since 1970 UTC (timestamp columns)
  std::vector<double> reading_raw;              // as written, reading_unit
  TimeSeries force;                             // converted: s on the logger's clock, N
  std::string conversion;                       // the formula used
  std::vector<std::string> repairs;             // one line per repair (see RepairLog::describe)
  std::map<std::string, double> repair_counts;  // per kind
};

struct FramesRecord {
  bool present = false;
  std::string pattern;  // files.frames or the video path
  bool video = false;
  std::vector<std::string> files;   // relative paths
  std::vector<std::string> sha256;  // per file
  bool pixels_embedded = false;
  std::vector<std::uint64_t> pixel_shape;  // frames, height, width, channels
  // The camera's numbering (image sequences): frame number n was taken at (n - first_number)
  // / fps. Derived from the file names and the manifest, in the record and at ingest alike.
  long long first_number = 0;
  std::vector<long long> numbers;  // per file in `files`
  std::vector<long long> missing;  // declared missing (files.missing_frames)

  // Takes the numbering's first number, numbers and declared-missing frames.
  void setNumbering(const FrameNumbering& numbering);
};

struct ExperimentRecord {
  int schema_version = kRecordSchemaVersion;
  std::string graintwin_version;             // of the writer
  std::string created_utc;                   // ISO-8601 time of the ingest
  std::string source_directory;              // experiment folder as given (relative to the ingest's
                                             //   current directory when given so)
  std::string source_directory_absolute;     // the same, absolute ("" in older records)
  std::string source_directory_from_record;  // the same relative to the record file's folder
                                             //   (written by writeRecord, read by readRecord;
                                             //   "" if unknown)
  ExperimentManifest manifest;               // parsed; manifest.text is stored verbatim
  LoadCellRecord load_cell;
  FramesRecord frames;
  std::vector<ScalarObservable> observables;
  std::vector<SeriesObservable> series;            // under /observables (force_time, ...)
  std::vector<SeriesObservable> derived;           // under /derived (discharged mass against time)
  std::map<std::string, double> events;            // /events attributes, s
  std::map<std::string, std::string> event_notes;  // /events text attributes (sources)
  std::vector<std::string> warnings;
  std::vector<InputFileRecord> inputs;

  const ScalarObservable* observable(const std::string& key) const;
  const SeriesObservable* seriesObservable(const std::string& key) const;
};

// Writes `record` to `path` atomically. Embedded bytes and pixels are read from the input files
// (`experiment_dir` + relative path) while writing, so memory stays bounded.
void writeRecord(const ExperimentRecord& record, const std::string& experiment_dir,
                 const std::string& path);

// Reads a record back (without embedded file bytes or pixels). Refuses files that are not
// graintwin experiment records and schema versions it does not know, with an InputError.
ExperimentRecord readRecord(const std::string& path);

// The verbatim bytes of an embedded input file (role "load_cell_csv").
std::string readEmbeddedLoadCellFile(const std::string& path);
// The frames of the record at `path` checked as ingest checks a folder's (frames.h): the
// numbering of /frames/files against the manifest, the pixels' shape against the file list
// and camera.resolution_px, every embedded frame read. Returns the numbering; InputError
// naming the record and the key or HDF5 object.
FrameNumbering checkRecordFrames(const ExperimentRecord& record, const std::string& path);

// Decoded frame `index` from the record: rows x cols x channels, row-major uint8.
std::vector<std::uint8_t> readEmbeddedFrame(const std::string& path, size_t index);

// A human-readable summary for `graintwin inspect`.
std::string describeRecord(const ExperimentRecord& record);

// `graintwin inspect FILE`: describeRecord() for experiment records; for other graintwin HDF5
// files (a simulation's result.h5: schema in the root's or /metadata's attributes) the schema,
// version, creation and the /observables in the shared layout. InputError for files that are
// not HDF5 or carry no graintwin schema, and for unknown experiment-record versions.
std::string inspectFile(const std::string& path);

}  // namespace graintwin::ingest
