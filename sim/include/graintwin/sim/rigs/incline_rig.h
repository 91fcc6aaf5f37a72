// The inclined plane (shared/reference/rigs.md): a particle resting on a plane of the particle
// or the boundary material, the plane tilted slowly until the particle slips; mu_s = tan of the
// slip angle. Read from TOML (datasets/rigs/incline.toml, keys in docs/rigs.md).
//
// Frame: the plane turns about the y axis through the origin, where the particle rests; at tilt
// theta its normal is (sin theta, 0, cos theta) and it descends towards +x. The particle's
// orientation is given in the plane's frame (x down the slope, z along the normal): a clump
// lying flat slides instead of rolling (a pair with its axis along x), a sphere needs
// `lock_rotation` (rolling blocked), else it rolls at tan theta ~ mu_r.
#pragma once

#include <string>

#include "graintwin/core/config.h"
#include "graintwin/sim/rigs/drop_rig.h"
#include "graintwin/sim/rigs/rig_setup.h"
#include "graintwin/sim/rigs/single_particle.h"

namespace graintwin::sim::rigs {

struct InclineRigDef {
  std::string name;    // the rig's name, for outputs
  std::string source;  // the file it was read from
  ParticlePickDef particle;
  Quaternion orientation;                     // particle frame -> plane frame
  SurfaceKind plane = SurfaceKind::boundary;  // the plane's material
  double start_angle = 0;         // rad, tilt while the particle settles, [0, max_angle)
  double tilt_rate = 0.0349;      // rad/s, tilting speed (> 0; slow: quasi-static)
  double max_angle = 1.2;         // rad, the tilt stops here: no slip below it (<= 85 deg)
  double settle_time = 0.05;      // s, at start_angle before the tilting starts
  double slip_distance = 1e-4;    // m, slid along the plane that counts as slip (> 0)
  double sample_interval = 1e-3;  // s, of the tilt and displacement series
  RigRunDef run;
};

// Reads a rig file's root table (`[rig] type = "incline"`); errors name the file, line and key.
InclineRigDef readInclineRig(const ConfigTable& root);

}  // namespace graintwin::sim::rigs
