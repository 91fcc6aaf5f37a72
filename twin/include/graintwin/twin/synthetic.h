// `graintwin make-synthetic`: a slump recording made by the simulator and the renderer, labelled
// synthetic, with the parameters that made it (docs/twin.md). It runs a rig with a material,
// renders the frames through a side camera with vision's renderer and camera effects, and
// writes an experiment folder that `graintwin ingest` and `graintwin twin` read:
//   manifest.toml          the rig's dimensions, the camera (scale, origin, intrinsics), frames,
//                          events.release_frame; experiment.operator says "synthetic"
//   rig.toml, material.toml  the rig and material descriptions as run (overrides applied)
//   frames/frame_%04d.png  still frames of the filled column (the release state), then one frame
//                          every 1/fps after the release until the pile is at rest, then
//                          `rest_frames` more at rest; frames/background.png: the empty base
//   truth.json             the rig's own measurements of the run (observables.md keys)
//   README.md              how it was made
// Deterministic: the same inputs and seed give the same files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "graintwin/twin/slump_capture.h"

namespace graintwin::twin {

struct SyntheticCamera {
  int width = 400, height = 300;  // px
  double mm_per_px = 0.5;         // mm/px in the plane of the pile axis
  double fps = 10;                // 1/s
  double focal_px = 3000;         // px, pinhole focal length (distance = focal x scale)
  double origin_u = -1;           // px, image column of the pile axis (-1: the centre)
  double origin_v = -1;           // px, image row of the base surface (-1: height - 30); the
                                  //   principal point's row too: the camera is level with the
                                  //   base (a shifted sensor), so it sees the pile's profile
                                  //   in the axis plane, not the base's top face
  double blur_sigma = 0.8;        // px, defocus
  double gradient = 0.10;         // -, illumination gradient across the frame
  double noise_sigma = 0;         // -, sensor noise (fraction of full scale); 0 keeps PNGs small
  int still_frames = 4;           // frames of the filled column before the release (>= 3)
  int rest_frames = 2;            // frames of the pile at rest after it stopped
};

// The load cell of a synthetic hopper recording.
struct HopperLog {
  double tare = 3.2;           // N, reading of the empty platform (ingest tares it off)
  double noise_sigma = 0.005;  // N, Gaussian noise of each reading
  double pre_gate = 0.5;       // s of empty-platform readings before the gate opens
  double clock_offset = 2.0;   // s, the logger's clock at the gate opening
};

struct SyntheticOptions {
  std::string rig;                     // rig description (datasets/rigs/*.toml)
  std::string material;                // material description
  std::vector<std::string> overrides;  // --set, as for graintwin sim
  std::uint64_t seed = 1;              // run.seed (sizes, placement)
  int threads = -1;                    // -1: as the rig says
  std::string output;                  // experiment folder to write
  std::string id;                      // experiment id ("" = "<rig name>-synthetic-<seed>")
  std::string command_line;            // for the README
  SyntheticCamera camera;              // slump
  HopperLog load_cell;                 // hopper
  RunProgress progress;
  WarningSink warn;  // the rig's plausibility warnings, before the run (truth.json's warnings
                     //   and README.md hold them too)
};

struct SyntheticResult {
  int frames = 0;                // frames written (background not counted)
  int release_frame = 0;         // index of the release frame
  std::uintmax_t png_bytes = 0;  // bytes of all PNGs
  size_t load_cell_rows = 0;     // hopper: rows of loadcell.csv
  double simulated_time = 0;     // s
  double wall_time = 0;          // s
};

SyntheticResult makeSyntheticSlump(const SyntheticOptions& options);

// A hopper rig (`[rig] type = "hopper"`): a load-cell recording, no frames. The folder holds
// manifest.toml ([rig.hopper], [rig.platform], [rig.fill] with the filled mass, [load_cell],
// events.gate_open_time_s, [analysis] as the rig's measurement), loadcell.csv (the platform's
// normal force at the rig's sampling rate with `load_cell`'s tare and noise, the platform empty
// for pre_gate before the gate opens), rig.toml, material.toml, truth.json, README.md.
SyntheticResult makeSyntheticHopper(const SyntheticOptions& options);

}  // namespace graintwin::twin
