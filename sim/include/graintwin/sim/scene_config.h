// Reads a simulation definition from TOML (the one place where config keys meet the
// definition structs). Keys carry their unit in the name (dt_s, radius_m, density_kg_m3).
// Unknown keys and out-of-range values are refused with file, line and key.
//
// [simulation]  dt_s, end_time_s, gravity_m_s2, domain_min_m, domain_max_m,
//               leaving_domain (stop|delete), skin_m, threads,
//               seed, rolling_model (edem|cdt|epsd|none), cohesion_model (none|linear|capillary),
//               snapshot_interval_s, wall_record_interval_s,
//               wall_force_sampling, max_speed_m_s, expected_impact_speed_m_s,
//               allow_unsafe_dt, rest_kinetic_energy_j, rest_min_time_s
// [[material]]  name, youngs_modulus_pa, poisson_ratio, density_kg_m3
// [[interaction]] materials = ["a", "b"], static_friction, rolling_friction, restitution,
//               rolling_damping, cohesion_energy_density_j_m3, surface_tension_n_m,
//               contact_angle_deg, bridge_volume_m3, moisture_content_wb, liquid_density_kg_m3,
//               bridges_per_particle, limit_normal_force
// [[sphere]]    material, position_m, radius_m, velocity_m_s, angular_velocity_rad_s, frozen
// [[shape]]     name, scale, [[shape.sphere]] center_m, radius_m (a clumped-sphere particle)
// [[fill]]      material, shape (optional: clumps of that shape), count, region_min_m,
//               region_max_m, spacing_factor, velocity_m_s, velocity_jitter_m_s,
//               [fill.size] (see size distribution keys in docs/config.md)
// [[pour]]      material, shape, count | solid_fraction (pack), method (attempts|pack),
//               [pour.size], region (box|cylinder|mesh), region_min_m, region_max_m |
//               center_m, radius_m, height_m | mesh, rate_per_s (0: all at once), start_s,
//               interval_s, velocity_m_s, velocity_jitter_m_s, attempts
// [[wall]]      name, type (plane|disk|annulus|cylinder), material, point_m, normal, radius_m,
//               inner_radius_m, length_m, inside, remove_at_s, [[wall.motion]] start_s, end_s,
//               velocity_m_s, angular_velocity_rad_s, pivot_m
// [[mesh]]      name, material, file (STL, relative to the config), units (mm|m), translation_m,
//               rotation_axis, rotation_deg, remove_at_s, [[mesh.motion]] as for walls
// [[sink]]      name, region_min_m, region_max_m (particles entering are deleted)
#pragma once

#include <string>
#include <vector>

#include "graintwin/core/config.h"
#include "graintwin/sim/mesh/stl.h"
#include "graintwin/sim/simulation_def.h"

namespace graintwin::sim {

SimulationDef readSimulationDef(const ConfigTable& root);
SizeDistributionDef readSizeDistribution(const ConfigTable& table);
MaterialDef readMaterial(const ConfigTable& table);
InteractionDef readInteraction(const ConfigTable& table);
WallDef readWall(const ConfigTable& table);
ClumpShapeDef readClumpShape(const ConfigTable& table);
PourDef readPour(const ConfigTable& table);
MeshWallDef readMeshWall(const ConfigTable& table);

// Prints what readStl reported for the mesh `mesh_name` read from `file` (dropped degenerate
// facets, normals against the winding) on stderr, a line each:
// "warning: FILE (mesh 'NAME'): ...". For every mesh read from an STL file ([[mesh]], a drum
// rig's mesh wall).
void printStlWarnings(const StlReport& report, const std::string& file,
                      const std::string& mesh_name);

}  // namespace graintwin::sim
