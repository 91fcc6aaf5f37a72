// A rig run's inputs: a rig description (datasets/rigs/*.toml, `[rig]`) and a material file
// (datasets/materials/*.toml), each read in full with unknown keys refused and errors located
// (file, line, key), and `--set key=value` overrides routed to the file that holds the key.
//
// Routing: a dotted key goes to the material file when its first table is one of the material
// file's (material, contact_models, boundary, particle_particle, particle_boundary, particles),
// else to the rig file; a bare key goes to the one file that has it (an error when both or
// neither do). Short names for sweeps: mu_s, mu_r, cor, cohesion_j_m3 (particle_particle's
// static_friction, rolling_friction, restitution, cohesion_energy_density_j_m3),
// fill_height_mm (fill.height_mm), e_pa (material.simulation_youngs_modulus_pa).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "graintwin/core/config.h"
#include "graintwin/sim/rigs/material_set.h"
#include "graintwin/sim/rigs/rig_plausibility.h"
#include "graintwin/sim/rigs/slump_rig.h"

namespace graintwin::sim::rigs {

// The full dotted key of a short name (mu_s, mu_r, cor, cohesion_j_m3, fill_height_mm, e_pa);
// any other key unchanged.
std::string expandKeyAlias(const std::string& key);
// True when `table` is one of the material file's tables (material, contact_models, boundary,
// particle_particle, particle_boundary, particles): a --set key there goes to the material.
bool isMaterialTable(const std::string& table);

// True when the TOML file at `path` has a [rig] table (a rig description, not a scene).
bool isRigFile(const std::string& path);

// The rig kinds a description's `[rig] type` may name.
inline const std::vector<std::string>& rigTypes() {
  static const std::vector<std::string> t{"slump", "hopper", "drop", "incline", "drum"};
  return t;
}
// `[rig] type` of the rig file at `path` (one of rigTypes(); a located InputError otherwise).
std::string rigType(const std::string& path);

// What a rig run's outputs record of its inputs.
struct RigSources {
  std::string rig_path, material_path;  // as given
  std::string rig_text, material_text;  // verbatim, before overrides
  std::vector<std::string> overrides;   // as routed: "rig:key=value" or "material:key=value"
  std::vector<std::string> warnings;    // implausible dimensions (rig_plausibility.h)
};

// Reads both files with the overrides routed and applied: `read_rig` reads the rig file's root
// table, the material set is returned; unknown keys are refused in both. Throws InputError
// naming file, line and key.
MaterialSet loadRigFiles(const std::string& rig_path, const std::string& material_path,
                         const std::vector<std::string>& overrides,
                         const std::function<void(const ConfigTable&)>& read_rig,
                         RigSources& sources);

// A rig of any kind with its material: `Def read(const ConfigTable& root)` reads the rig.
template <class Def>
struct RigInputs {
  Def rig;
  MaterialSet material;
  RigSources sources;
};

template <class Def>
RigInputs<Def> loadRigInputs(const std::string& rig_path, const std::string& material_path,
                             const std::vector<std::string>& overrides,
                             Def (*read)(const ConfigTable&)) {
  RigInputs<Def> in;
  in.material = loadRigFiles(
      rig_path, material_path, overrides, [&](const ConfigTable& t) { in.rig = read(t); },
      in.sources);
  in.sources.warnings = rigPlausibilityWarnings(in.rig, in.material);
  return in;
}

struct SlumpInputs {
  SlumpRigDef rig;
  MaterialSet material;
  std::string rig_path, material_path;  // as given
  std::string rig_text, material_text;  // verbatim, before overrides
  std::vector<std::string> overrides;   // as routed: "rig:key=value" or "material:key=value"
  std::vector<std::string> warnings;    // implausible dimensions (rig_plausibility.h)
};

// Reads both files with the overrides applied and checks the dimensions' plausibility
// (warnings). Throws InputError naming file, line and key.
SlumpInputs loadSlumpInputs(const std::string& rig_path, const std::string& material_path,
                            const std::vector<std::string>& overrides = {});

}  // namespace graintwin::sim::rigs
