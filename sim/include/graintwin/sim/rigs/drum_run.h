// The rotating drum's scene, protocol and measurement (drum_rig.h): pour the fill into the
// resting drum, let it settle, turn the drum from then on (Simulation::setWallMotion /
// setMeshMotion), let the flow settle into the rotation, then sample the free surface
// (drum_surface.h) every sample interval over the window. dynamic_angle = the mean of the
// samples' fitted angles, with their standard deviation; free_surface = the mean height per
// grid cell over the samples (cells with material in at least half of them). The protocol is
// four phases of the run driver (run_driver.h): "fill", "settle", "spin_up" and "measure"; the
// samples taken so far and the phases' times go into checkpoints.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "graintwin/core/time_series.h"
#include "graintwin/sim/rigs/drum_rig.h"
#include "graintwin/sim/rigs/drum_surface.h"
#include "graintwin/sim/rigs/material_set.h"
#include "graintwin/sim/run_driver.h"
#include "graintwin/sim/simulation_def.h"

namespace graintwin::sim::rigs {

struct DrumScene {
  SimulationDef def;          // the fill: drum at rest, the pour running
  size_t fill_count = 0;      // particles (or clumps) poured
  double fill_mass = 0;       // kg, expected (count x mean particle mass)
  double cohesion_pp = 0;     // J/m^3, particle-particle C_e used
  std::vector<size_t> walls;  // indices of the drum's analytic walls in def.walls
  int mesh = -1;              // index of the drum mesh in def.meshes, -1: analytic
};

DrumScene buildDrumScene(const DrumRigDef& rig, const MaterialSet& m);

// The drum's rotation from `start` [s] to `end` [s] about the y axis at rig.rpm.
std::vector<MotionSegmentDef> drumRotation(const DrumRigDef& rig, double start, double end);

struct DrumMeasurement {
  double rotation_start = 0;     // s
  bool poured = false;           // every particle was placed by fill.time_limit_s
  size_t particles = 0;          // spheres in the drum at the end
  double dynamic_angle = 0;      // rad, mean over the samples
  double dynamic_angle_std = 0;  // rad, standard deviation over the samples
  double fit_stderr = 0;         // rad, mean standard error of the samples' fits
  bool rises_to_right = false;   // majority of the samples
  int samples = 0;               // valid samples
  DrumSurface surface;           // m, the time-averaged free surface (its fit as well)
  TimeSeries angle;              // rad, per sample
  double end_time = 0;           // s
  std::int64_t steps = 0;
  std::vector<std::string> warnings;
  SimulationDef definition;  // with the rotation, for outputs
  bool interrupted = false;  // stopped by control.stop_requested: only the state so far
  std::string phase;         // the phase it ended in
};

// The sampled spheres (moving particles) in the drum frame (x, z from the axis); `body`, when
// given, receives each sphere's particle (bedSpheres).
SphereSet drumSpheres(const Simulation& sim, std::vector<std::int64_t>* body = nullptr);

// Called at every free-surface sample of the window with every sampled sphere (drumSpheres,
// drum frame), e.g. to render the time-averaged view the camera sees.
using DrumSampleHook = std::function<void(const SphereSet&)>;

// `progress` is called every 500 steps; `control` adds checkpoints, stop requests, resuming and
// phase progress; `on_sample` (may be empty) sees each sample's spheres.
DrumMeasurement runDrum(const DrumScene& scene, const DrumRigDef& rig,
                        const std::function<void(const Simulation&)>& progress = {},
                        std::unique_ptr<Simulation>* final_state = nullptr,
                        const RunControl& control = {}, const DrumSampleHook& on_sample = {});

}  // namespace graintwin::sim::rigs
