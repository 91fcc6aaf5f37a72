// The experiment manifest (TOML): what the operator knows about a recording. Documented in
// docs/manifest.md. Every length is given in mm in the file (the key says so) and held in m
// here; unknown keys, missing required keys and impossible values are refused with the file,
// line, column and key.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "graintwin/core/onset_detection.h"
#include "graintwin/ingest/load_cell_csv.h"

namespace graintwin::ingest {

inline constexpr int kManifestSchemaVersion = 1;

// The rig types; "slump" covers the swing-arm tester and the lifted cylinder ([rig.release]).
enum class RigType { hopper, slump, drop_test, inclined_plane, rotating_drum };
std::vector<std::string> rigTypeNames();
std::string rigTypeName(RigType type);

// One rig dimension as the manifest gave it, for the record.
struct RigParameter {
  std::string key;  // "<sub-table>.<key>" as in the rig descriptions, e.g. "tube.inner_diameter_mm"
  double value = 0;  // in the unit the key names (mm, mm/s, deg, rpm, kg, -)
  std::string unit;  // that unit, e.g. "mm"
};

// The rig in the sub-tables of the simulator's rig descriptions (datasets/rigs/*.toml):
// [rig.tube], [rig.fill], [rig.release], [rig.base] for slump testers; [rig.hopper],
// [rig.platform], [rig.fill] for the hopper; [rig.drop], [rig.plane], [rig.drum].
struct RigDescription {
  RigType type = RigType::hopper;
  std::string name;  // optional rig name, e.g. "slump-60mm"
  // Slump testers
  double tube_inner_diameter = 0;  // m
  double fill_height = 0;          // m, fill height in the tube (or the hopper)
  double base_diameter = 0;        // m, diameter of the base the pile forms on
  std::string base;                // "granular" (pipe of frozen material) or "plate"
  std::string release;             // "swing_arm" or "lift"
  double lift_speed = 0;           // m/s, lift release only
  // Flat-bottomed hopper
  double hopper_inner_diameter = 0;  // m, of the vertical-walled hopper (0 if square)
  double hopper_inner_width = 0;     // m, side of a square hopper (0 if round)
  double opening_diameter = 0;       // m, centred opening in the flat base
  double drop_height = 0;  // m, outlet to load platform (hopper) or release height (drop test)
  double fill_mass = 0;    // kg, mass filled into the hopper; 0 = not weighed
  // Rotating drum
  double drum_diameter = 0;   // m
  double drum_depth = 0;      // m
  double rotation_speed = 0;  // rad/s
  double fill_fraction = 0;   // -, of the drum volume; 0 = not given (measured from the image)
  // Inclined plane
  std::string surface;  // boundary material the particle rests on

  std::vector<RigParameter> parameters;  // every dimension as given, in file order
};

struct MaterialInfo {
  std::string name;           // e.g. "washed coal"
  double moisture_wb = 0;     // -, wet-basis moisture fraction (manifest: percent)
  double top_size = 0;        // m, largest particle size; 0 = not stated
  std::string material_file;  // optional path of a material description (datasets/materials)
};

struct PixelScale {
  double m_per_px = 0;  // m per pixel; 0 = to be measured (by vision) from the reference below
  // What to measure it from when not given directly ([camera.scale_reference]):
  std::string reference;        // "points", "aruco", "checkerboard" or "reference_width"
  double reference_length = 0;  // m: points apart / marker side / object width
  double reference_points_px[4] = {0, 0, 0, 0};  // px, x1 y1 x2 y2 ("points")
  std::string aruco_dictionary;   // OpenCV dictionary name ("aruco"), default DICT_4X4_50
  int inner_corners[2] = {0, 0};  // checkerboard inner corners (columns, rows)
  double square_size = 0;         // m, checkerboard square side
  int band_px[4] = {0, 0, 0, 0};  // px, x y width height of the band holding the reference width
  std::string image;              // image to measure the reference in (relative to the folder)
};

struct CameraIntrinsics {
  bool present = false;
  double fx = 0, fy = 0;           // px, focal lengths
  double cx = 0, cy = 0;           // px, principal point
  std::vector<double> distortion;  // -, OpenCV distortion coefficients
};

struct CameraInfo {
  bool present = false;
  double fps = 0;     // frames per second; 0 = not stated (only an averaged image given)
  int width_px = 0;   // px, image width
  int height_px = 0;  // px, image height
  PixelScale scale;   // pixel scale or how to measure it
  bool has_roi = false;
  int roi_px[4] = {0, 0, 0, 0};                    // px, x y width height of the region of interest
  std::optional<double> base_row_px;               // px, image row of the base (vision's hint)
  std::optional<std::array<double, 2>> origin_px;  // px, image point of the world origin
  CameraIntrinsics intrinsics;                     // optional lens model
  double exposure = 0;                             // s, exposure time; 0 = not stated
  std::string model, serial, lens, notes;          // free text
};

struct LoadCellInfo {
  bool present = false;
  double sampling_rate = 0;  // Hz; 0 = from the logged times
  LoadCellCsvOptions csv;    // dialect, columns, units, repairs
  bool has_calibration = false;
  double calibration_factor = 1;  // in calibration_unit (output per raw unit)
  std::string calibration_unit;   // "N/mV", "kg/V", "N/counts"; empty = a gain on N or kg readings
  double calibration_offset = 0;  // in the reading's unit: the reading at zero load
  double gravity = 9.80665;       // m/s^2, local gravity for force <-> mass
};

struct FileRefs {
  std::string load_cell_csv;  // path relative to the experiment folder; empty = none
  std::string frames;         // printf-style pattern "frames/f_%05d.png"; empty = none
  int first_frame = -1;       // index of the first frame; -1 = 0 or 1, whichever exists
  long long frame_count = 0;  // frames the camera recorded from first_frame on, missing ones
                              //   included; 0 = not stated
  std::vector<long long> missing_frames;  // frame numbers the camera did not deliver
  std::string video;                      // video file; empty = none
  std::string averaged_image;  // one time-averaged image (a rotating drum's); empty = none
};

struct EventHints {
  std::optional<double> gate_open_time;  // s on the load-cell clock (numeric time columns)
  std::optional<std::string> gate_open_timestamp;  // ISO-8601, for timestamp time columns
  std::optional<long long> release_frame;          // frame index at which the tube is released
  std::optional<double> release_time;              // s on the camera clock
};

struct AnalysisSettings {
  signals::OnsetSettings onset;  // arrival detection
  double flow_fit_low = 0.2;     // -, fraction of the discharged mass where the flow fit starts
  double flow_fit_high = 0.8;    // -, where it ends
  double settle_window = 0;      // s, tail for the final reading; 0 = last 10 % after arrival
};

struct RecordOptions {
  bool embed_load_cell_file = true;  // store the CSV bytes verbatim in the record
  bool embed_frames = true;          // store decoded frames (chunked, compressed)
};

struct ExperimentManifest {
  std::string source;  // manifest path as given
  std::string text;    // the manifest verbatim
  int schema_version = kManifestSchemaVersion;
  std::string id;             // experiment id
  std::string date;           // ISO-8601 date (or date-time) of the test
  std::string operator_name;  // who ran it
  std::string notes;          // free text
  RigDescription rig;
  MaterialInfo material;
  CameraInfo camera;
  LoadCellInfo load_cell;
  FileRefs files;
  EventHints events;
  AnalysisSettings analysis;
  RecordOptions record;
};

// Parses and validates manifest text; `source` names it in errors. Checks values, not files.
ExperimentManifest parseManifest(std::string_view text, const std::string& source);
// Reads and validates a manifest file.
ExperimentManifest readManifest(const std::string& path);

}  // namespace graintwin::ingest
