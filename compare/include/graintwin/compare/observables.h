// One side of a comparison (the experiment or the simulation): the observables of
// shared/reference/observables.md, each optional, each with its measurement uncertainty where
// known, plus the image sequence and the provenance the report shows. SI inside (m, s, kg, N,
// rad, kg/m^3); mm and deg only at the JSON and report edges.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "graintwin/compare/drum_data.h"
#include "graintwin/core/pile_profile.h"
#include "graintwin/core/time_series.h"

namespace graintwin::compare {

// A measured scalar and its one standard uncertainty (same unit), when known.
struct Quantity {
  double value = 0;                   // SI unit of the field that holds it
  std::optional<double> uncertainty;  // same unit, one standard uncertainty, >= 0
};

// Pile observables (slump pile, the pile under a hopper, any heap).
struct PileData {
  std::optional<PileProfile> profile;     // m: side view x (any origin: compare centres it on
                                          // the detected pile axis) and height h above the base
  std::optional<Quantity> pile_height;    // m, highest point of the surface above the base
  std::optional<Quantity> base_diameter;  // m, width at the base along the camera's axis
  std::optional<Quantity> angle_left;     // rad, flank fit (uncertainty: fit standard error)
  std::optional<Quantity> angle_right;    // rad, flank fit (uncertainty: fit standard error)
  std::optional<Quantity> bulk_density;   // kg/m^3, loose-poured, before release
  std::optional<bool> column_failed;      // did the column collapse (< 90 % of fill height)
  double profile_height_uncertainty = 0;  // m, one standard uncertainty of each h(x) sample
                                          // (e.g. one pixel in the image; 0 = unknown)
};

// Hopper-discharge observables.
struct HopperData {
  std::optional<TimeSeries> force_time;     // s from the gate opening (own clock), N
  std::optional<double> force_noise_sigma;  // N, one-sigma noise of a force_time sample
  std::optional<Quantity> arrival_time;     // s after the gate opening
  std::optional<Quantity> discharged_mass;  // kg, final platform force / g
  std::optional<Quantity> discharge_time;   // s, between 5 % and 95 % of the discharged mass
  std::optional<Quantity> mass_flow_rate;   // kg/s, steady slope of the discharged mass
  std::optional<Quantity> drained_angle;    // rad, material left on the hopper's flat base
  std::optional<double> drop_height;        // m, outlet to platform (free fall t_f = sqrt(2h/g))
  std::optional<PileData> pile_below;       // the pile on the platform
};

// One image of a side: encoded PNG bytes, or a PNG file to read when the report is written.
struct ImageFrame {
  double time = 0;      // s on the sequence's own clock (the clock of `release_time`)
  std::string png;      // encoded PNG bytes (binary); empty = read `path`
  std::string path;     // PNG file, used when `png` is empty
  std::string caption;  // shown under the image (e.g. the frame's file name)
};

// Images of one side, aligned across sides by the release frame (slump: the tube's release;
// hopper: the gate opening).
struct ImageSequence {
  std::vector<ImageFrame> frames;      // in increasing time
  std::optional<double> release_time;  // s on the frames' clock: the release frame's time
                                       // (absent: the frames' clock starts at the release)
};

// Where a side comes from, for the report: shown verbatim (escaped), never interpreted.
struct Provenance {
  std::string source;   // record, run directory or recording folder as given
  std::string kind;     // e.g. "lab recording", "synthetic recording (simulator + renderer)",
                        // "simulation (particles)", "simulation (rendered + vision)"
  std::string version;  // graintwin version that produced the observables
  std::vector<std::pair<std::string, std::string>> hashes;      // (file or role, sha256 hex)
  std::vector<std::pair<std::string, std::string>> parameters;  // (name, value as text)
  std::string segmentation;         // how its images were segmented ("background subtraction
                                    //   with <file>", "Otsu threshold"); "" = no images
  std::string segmentation_reason;  // why that method
};

struct Observables {
  std::string label;  // "experiment", "simulation", ...: names the side in plots and tables
  Provenance provenance;
  std::optional<PileData> pile;      // slump or heap tests
  std::optional<HopperData> hopper;  // hopper-discharge tests
  std::optional<DrumData> drum;      // rotating-drum tests
  ImageSequence images;
};

// Pile observables from a measured profile (core's measurePile with `window`): profile, pile
// height, base diameter and both flank angles with their fit standard errors (a flank without
// a valid fit is left absent). Bulk density and column_failed are not read off a profile.
PileData pileDataFromProfile(const PileProfile& profile, const FlankWindow& window = {});

}  // namespace graintwin::compare
