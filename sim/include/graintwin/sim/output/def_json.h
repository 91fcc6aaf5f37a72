// The fully resolved simulation definition as JSON: every field, its unit in the key name
// (the config's key names: dt_s, radius_m, density_kg_m3), defaults filled in. Stored in
// result.h5's /metadata so that a result says exactly what produced it.
#pragma once

#include <nlohmann/json.hpp>

#include "graintwin/sim/simulation_def.h"

namespace graintwin::sim {

nlohmann::json toJson(const SimulationDef& def);
nlohmann::json toJson(const MaterialDef& material);
nlohmann::json toJson(const InteractionDef& interaction);
nlohmann::json toJson(const SizeDistributionDef& size);
nlohmann::json toJson(const WallDef& wall);
nlohmann::json toJson(const MeshWallDef& mesh);  // the mesh by file, size and pose

// [x, y, z] as a JSON array.
nlohmann::json toJson(const Vec3& v);

}  // namespace graintwin::sim
