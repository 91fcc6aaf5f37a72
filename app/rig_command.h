// graintwin sim RIG.toml --material MATERIAL.toml [--set key=value ...] -o OUTDIR: runs a rig
// (datasets/rigs, docs/rigs.md) with a material (datasets/materials) and prints the measured
// observables. Called by the sim command when --material is given.
#pragma once

#include <string>
#include <vector>

namespace graintwin::app {

struct RigRunOptions {
  std::string rig;                     // RIG.toml
  std::string material;                // MATERIAL.toml
  std::string output;                  // OUTDIR
  std::vector<std::string> overrides;  // --set key=value, routed to the file holding the key
  int threads = -1;                    // --threads; -1: as the rig says
  bool vtk = true;                     // --no-vtk clears it
  double checkpoint_every = 60;        // --checkpoint-every-s: wall-clock s; 0: no checkpoints
  bool resume = false;                 // --resume: continue from OUTDIR/checkpoint.bin
};

void runRig(const RigRunOptions& options);
// The drop test, inclined plane and rotating drum (`[rig] type` "drop", "incline", "drum";
// cmd_rig_small.cpp).
void runSmallRig(const RigRunOptions& options, const std::string& type);
// The flat-bottomed hopper (`[rig] type = "hopper"`): fill, gate, discharge, measure
// (cmd_rig_hopper.cpp).
void runHopperRig(const RigRunOptions& options);

}  // namespace graintwin::app
