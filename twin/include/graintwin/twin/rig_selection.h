// The simulator's rig for a recording: a rig description (datasets/rigs/*.toml) chosen for the
// manifest, with the manifest's rig dimensions as overrides (the manifest's [rig.<table>] keys
// are the description's [<table>] keys, docs/manifest.md), so the simulation is built with the
// lab's tube diameter, fill height, base and release and the description's simulation-only
// settings (pour, time step, rest criteria, measurement window). docs/twin.md lists the order.
#pragma once

#include <string>
#include <vector>

#include "graintwin/ingest/manifest.h"

namespace graintwin::twin {

struct RigSelection {
  std::string rig_file;                // the rig description used
  std::string reason;                  // how it was chosen ("--rig", "rig.toml in the folder",
                                       //   "datasets/rigs/<rig.name>.toml", "default for type")
  std::vector<std::string> overrides;  // "table.key=value" from the manifest, in file order
};

// Chooses the description, first match: `explicit_rig` (--rig); `rig.toml` in the experiment
// folder; `<rigs_dir>/<rig.name>.toml`; `<rigs_dir>/<type default>` (slump: slump-60mm.toml,
// hopper: hopper-40mm.toml, rotating drum: drum-84mm.toml). Throws InputError (at the manifest's rig.type or rig.name) when none
// exists or the rig type has no simulator rig.
RigSelection selectRig(const ingest::ExperimentManifest& manifest, const std::string& folder,
                       const std::string& explicit_rig, const std::string& rigs_dir);

// The manifest's rig values as overrides of a rig description: every numeric dimension as given
// (ingest's RigDescription::parameters, in the unit of its key), the slump's release and base
// types; a hopper's inner_diameter_mm sets shape cylindrical, inner_width_mm shape rectangular
// with width_mm = depth_mm; fill.mass_kg (what the lab weighed) is not a rig setting; a drum's
// drum.rotation_rpm is the rig's drum.rpm, its drum.fill_fraction the rig's fill.fraction.
std::vector<std::string> manifestRigOverrides(const ingest::ExperimentManifest& manifest);

// Where an installed graintwin keeps the rig descriptions, relative to the install prefix
// (the executable's folder's parent; app/CMakeLists.txt's install rules put them there).
inline constexpr const char* kInstalledRigsDir = "share/graintwin/datasets/rigs";
// PREFIX/share/graintwin/datasets/rigs for the running executable PREFIX/bin/graintwin ("" when
// the executable's path is unknown), whether or not it exists.
std::string installedRigsDir();
// The datasets/rigs of the source tree graintwin was built from (an absolute path).
std::string sourceRigsDir();
// The bundled rig descriptions, for the default --rigs-dir: installedRigsDir() when that folder
// exists (an installed program), else sourceRigsDir() (a build tree or source checkout).
std::string bundledRigsDir();

}  // namespace graintwin::twin
