// The drop test, inclined plane and rotating drum forms of `graintwin sim RIG --material
// MATERIAL` (rig_command.h): run the rig, write OUTDIR/summary.json (the observables.md keys at
// its top level: restitution, slip_angle_deg, dynamic_angle_deg and free_surface),
// OUTDIR/result.h5 (snapshots, wall forces, /observables), OUTDIR/walls.csv and OUTDIR/vtk/, and
// print the summary.
#include <iostream>
#include <memory>

#include "graintwin/sim/rigs/rig_file.h"
#include "graintwin/sim/rigs/small_rig_observables.h"
#include "graintwin/sim/simulation.h"
#include "output_directory.h"
#include "rig_session.h"
#include "small_rig_outputs.h"

namespace graintwin::app {

namespace {

using namespace sim;

void runDropRig(const RigRunOptions& o) {
  auto in = rigs::loadRigInputs(o.rig, o.material, o.overrides, rigs::readDropRig);
  if (o.threads >= 0) in.rig.run.threads = o.threads;
  const double e = rigs::plateRestitution(in.rig, in.material);
  std::cerr << in.rig.name << ": " << in.rig.particle.shape << " dropped from "
            << in.rig.height * 1e3 << " mm in " << in.rig.orientations.size()
            << " orientation(s), input CoR " << e << "\n";
  const rigs::RigSources& src = in.sources;
  RigSession session(o, rigFingerprint(src.rig_text, src.material_text, src.overrides), 0,
                     adviseTimeStep(rigs::dropDef(in.rig, in.material, e)).warnings);
  std::unique_ptr<Simulation> last;
  const rigs::DropSeries d = rigs::runDrops(in.rig, in.material, e, &last, session.control());
  if (d.interrupted) session.interrupted(*last, d.phase, in.rig.name);
  const rigs::RigObservables obs = rigs::dropObservables(in.rig, in.material, d);
  writeSmallRigOutputs({&o, &in.sources, "rig_drop", in.rig.name, in.material.particle.name,
                        last.get(), &last->def(), &session.recorder(), session.elapsedSeconds(),
                        &obs, std::to_string(d.drops.size()) + " drop(s); the snapshots are the last",
                        session.resumedFromStep()});
  session.completed();
}

void runInclineRig(const RigRunOptions& o) {
  auto in = rigs::loadRigInputs(o.rig, o.material, o.overrides, rigs::readInclineRig);
  if (o.threads >= 0) in.rig.run.threads = o.threads;
  std::cerr << in.rig.name << ": " << in.rig.particle.shape << " on a tilting plane from "
            << in.rig.start_angle * 180 / 3.141592653589793 << " deg\n";
  const rigs::RigSources& src = in.sources;
  RigSession session(o, rigFingerprint(src.rig_text, src.material_text, src.overrides), 0,
                     adviseTimeStep(rigs::inclineDef(in.rig, in.material)).warnings);
  std::unique_ptr<Simulation> s;
  const rigs::InclineMeasurement r = rigs::runIncline(in.rig, in.material, &s, session.control());
  if (r.interrupted) session.interrupted(*s, r.phase, in.rig.name);
  const rigs::RigObservables obs = rigs::inclineObservables(in.rig, r);
  writeSmallRigOutputs({&o, &in.sources, "rig_incline", in.rig.name, in.material.particle.name,
                        s.get(), &s->def(), &session.recorder(), session.elapsedSeconds(), &obs,
                        r.slipped ? "slipped at t = " + std::to_string(r.slip_time) + " s"
                                  : "no slip up to the maximum tilt",
                        session.resumedFromStep()});
  session.completed();
}

void runDrumRig(const RigRunOptions& o) {
  auto in = rigs::loadRigInputs(o.rig, o.material, o.overrides, rigs::readDrumRig);
  if (o.threads >= 0) in.rig.run.threads = o.threads;
  const rigs::DrumScene scene = rigs::buildDrumScene(in.rig, in.material);
  std::cerr << in.rig.name << ": pouring " << scene.fill_count
            << (in.material.shapes.empty() ? " spheres" : " clumps") << ", dt = " << scene.def.dt
            << " s, " << in.rig.rpm << " rpm\n";
  const rigs::RigSources& src = in.sources;
  RigSession session(o, rigFingerprint(src.rig_text, src.material_text, src.overrides),
                     in.rig.run.snapshot_interval, adviseTimeStep(scene.def).warnings);
  std::unique_ptr<Simulation> s;
  const rigs::DrumMeasurement r = rigs::runDrum(scene, in.rig, {}, &s, session.control());
  if (r.interrupted) session.interrupted(*s, r.phase, in.rig.name);
  const rigs::RigObservables obs = rigs::drumObservables(in.rig, scene, r);
  writeSmallRigOutputs({&o, &in.sources, "rig_drum", in.rig.name, in.material.particle.name,
                        s.get(), &r.definition, &session.recorder(), session.elapsedSeconds(), &obs,
                        "rotating from t = " + std::to_string(r.rotation_start) + " s, " +
                            std::to_string(r.samples) + " surface samples",
                        session.resumedFromStep()});
  session.completed();
}

}  // namespace

void runSmallRig(const RigRunOptions& options, const std::string& type) {
  createOutputDirectory(options.output);
  if (type == "drop") return runDropRig(options);
  if (type == "incline") return runInclineRig(options);
  runDrumRig(options);
}

}  // namespace graintwin::app
