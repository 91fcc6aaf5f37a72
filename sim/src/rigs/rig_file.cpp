#include "graintwin/sim/rigs/rig_file.h"

#include <fstream>
#include <map>
#include <sstream>

namespace graintwin::sim::rigs {

namespace {

const std::map<std::string, std::string>& aliases() {
  static const std::map<std::string, std::string> a{
      {"mu_s", "particle_particle.static_friction"},
      {"mu_r", "particle_particle.rolling_friction"},
      {"cor", "particle_particle.restitution"},
      {"cohesion_j_m3", "particle_particle.cohesion_energy_density_j_m3"},
      {"fill_height_mm", "fill.height_mm"},
      {"e_pa", "material.simulation_youngs_modulus_pa"},
  };
  return a;
}

}  // namespace

bool isMaterialTable(const std::string& name) {
  for (const char* t : {"material", "contact_models", "boundary", "particle_particle",
                        "particle_boundary", "particles"})
    if (name == t) return true;
  return false;
}

std::string expandKeyAlias(const std::string& key) {
  const auto a = aliases().find(key);
  return a == aliases().end() ? key : a->second;
}

namespace {

// How many tables under `t` (itself included) hold the bare key `key`.
int countKey(const ConfigTable& t, const std::string& key) {
  int n = t.contains(key) ? 1 : 0;
  for (const std::string& k : t.keys()) {
    try {
      if (auto sub = t.optionalTable(k)) n += countKey(*sub, key);
    } catch (const InputError&) {
      // not a table
    }
  }
  return n;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}), "cannot read the file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Routed {
  std::vector<std::string> rig, material;
};

Routed route(const std::vector<std::string>& overrides, const std::string& rig_path,
             const std::string& material_path) {
  Routed out;
  const ConfigTable rig = ConfigTable::fromFile(rig_path);
  const ConfigTable mat = ConfigTable::fromFile(material_path);
  for (const std::string& o : overrides) {
    const size_t eq = o.find('=');
    if (eq == std::string::npos || eq == 0)
      GT_INPUT_ERROR((InputLocation{"", 0, 0, "--set"}), "expected key=value, got '" + o + "'");
    std::string key = o.substr(0, eq);
    key = expandKeyAlias(key);
    const std::string item = key + o.substr(eq);
    const size_t dot = key.find('.');
    if (dot != std::string::npos) {
      (isMaterialTable(key.substr(0, dot)) ? out.material : out.rig).push_back(item);
      continue;
    }
    const int in_rig = countKey(rig, key), in_mat = countKey(mat, key);
    if (in_rig + in_mat != 1)
      GT_INPUT_ERROR((InputLocation{"", 0, 0, "--set " + key}),
                     in_rig + in_mat == 0
                         ? "neither " + rig_path + " nor " + material_path + " has this key"
                         : "the key is ambiguous; give it with its table (e.g. fill.height_mm)");
    (in_mat == 1 ? out.material : out.rig).push_back(item);
  }
  return out;
}

}  // namespace

bool isRigFile(const std::string& path) {
  try {
    return ConfigTable::fromFile(path).contains("rig");
  } catch (const InputError&) {
    return false;
  }
}

std::string rigType(const std::string& path) {
  const ConfigTable root = ConfigTable::fromFile(path);
  return root.table("rig").choice("type", rigTypes());
}

MaterialSet loadRigFiles(const std::string& rig_path, const std::string& material_path,
                         const std::vector<std::string>& overrides,
                         const std::function<void(const ConfigTable&)>& read_rig,
                         RigSources& sources) {
  sources.rig_path = rig_path;
  sources.material_path = material_path;
  sources.rig_text = readText(rig_path);
  sources.material_text = readText(material_path);
  const Routed r = route(overrides, rig_path, material_path);
  for (const auto& o : r.rig) sources.overrides.push_back("rig:" + o);
  for (const auto& o : r.material) sources.overrides.push_back("material:" + o);
  const ConfigTable rig = ConfigTable::fromFile(rig_path, r.rig);
  read_rig(rig);
  rig.finish();
  const ConfigTable mat = ConfigTable::fromFile(material_path, r.material);
  MaterialSet material = readMaterialSet(mat);
  mat.finish();
  return material;
}

SlumpInputs loadSlumpInputs(const std::string& rig_path, const std::string& material_path,
                            const std::vector<std::string>& overrides) {
  SlumpInputs in;
  RigSources src;
  in.material = loadRigFiles(
      rig_path, material_path, overrides, [&](const ConfigTable& t) { in.rig = readSlumpRig(t); },
      src);
  in.rig_path = src.rig_path;
  in.material_path = src.material_path;
  in.rig_text = std::move(src.rig_text);
  in.material_text = std::move(src.material_text);
  in.overrides = std::move(src.overrides);
  in.warnings = rigPlausibilityWarnings(in.rig, in.material);
  return in;
}

}  // namespace graintwin::sim::rigs
