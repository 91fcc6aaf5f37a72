// The rotating drum (GranuDrum-like, shared/reference/rigs.md): a cylinder of given diameter and
// depth with its axis horizontal, partly filled by pouring, rotating at a set speed; the free
// surface and dynamic angle seen along the axis. Read from TOML (datasets/rigs/drum-84mm.toml,
// keys in docs/rigs.md); lengths in mm in the file, SI here.
//
// Frame: the drum axis is the y axis, the drum between y = 0 and y = depth, z up. The wall is
// analytic (a cylinder `drum_wall` and two end disks `drum_front`, `drum_back`) or a closed STL
// mesh (`drum_mesh`, axis along z in its file from z = 0 to the depth, turned onto y). A positive
// rpm turns the drum about +y (right-handed): the +x side moves down, the material rises on -x.
#pragma once

#include <string>

#include "graintwin/core/config.h"
#include "graintwin/sim/rigs/drop_rig.h"
#include "graintwin/sim/rigs/rig_setup.h"

namespace graintwin::sim::rigs {

struct DrumRigDef {
  std::string name;    // the rig's name, for outputs
  std::string source;  // the file it was read from
  // Drum.
  double diameter = 0.084;  // m, inner diameter (> 0)
  double depth = 0.04;      // m, inner depth along the axis (> 0)
  std::string mesh_file;    // STL of the drum (empty: analytic walls), resolved path
  double mesh_unit = 1e-3;  // m per STL unit
  SurfaceKind wall = SurfaceKind::boundary;  // the drum's material (mantle and end walls)
  double rpm = 10;                           // 1/min, rotation speed (> 0)
  // Fill.
  double fill_fraction = 0.5;     // -, share of the drum's volume the loose bulk fills (0, 0.65]
  double packing_fraction = 0;    // -, of the bulk, for the particle count; 0: the material's
                                  //    fill bulk density / solid density
  double pour_rate = 5000;        // 1/s, particles per second (> 0)
  double fill_settle_time = 0.3;  // s, after the last particle is placed, before rotating
  double fill_time_limit = 5;     // s, the pour must be done by then
  // Measurement.
  double rotation_settle_time = 2;  // s, rotating before the measurement starts
  double window = 2;                // s, the measurement window
  double sample_interval = 0.1;     // s, between free-surface samples in the window
  double chord_fraction = 0.5;      // -, middle part of the chord in the fit (observables.md)
  double grid = 1e-3;               // m, free-surface grid spacing
  RigRunDef run;
};

// Reads a rig file's root table (`[rig] type = "drum"`); errors name the file, line and key.
DrumRigDef readDrumRig(const ConfigTable& root);

}  // namespace graintwin::sim::rigs
