#include "graintwin/twin/rig_selection.h"

#include <filesystem>
#include <sstream>

#include "graintwin/core/error.h"

#include "graintwin/core/number_text.h"

#ifndef GRAINTWIN_DATA_DIR
#define GRAINTWIN_DATA_DIR "datasets"
#endif

namespace graintwin::twin {

namespace fs = std::filesystem;

namespace {

std::string defaultRigFor(ingest::RigType type) {
  switch (type) {
    case ingest::RigType::slump:
      return "slump-60mm.toml";
    case ingest::RigType::hopper:
      return "hopper-40mm.toml";
    case ingest::RigType::rotating_drum:
      return "drum-84mm.toml";
    default:
      return "";
  }
}

}  // namespace

std::string installedRigsDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return "";
  return (exe.parent_path().parent_path() / kInstalledRigsDir).lexically_normal().string();
}

std::string sourceRigsDir() {
  return std::string(GRAINTWIN_DATA_DIR) + "/rigs";
}

std::string bundledRigsDir() {
  const std::string installed = installedRigsDir();
  std::error_code ec;
  if (!installed.empty() && fs::is_directory(installed, ec)) return installed;
  return sourceRigsDir();
}

std::vector<std::string> manifestRigOverrides(const ingest::ExperimentManifest& m) {
  std::vector<std::string> out;
  for (const auto& p : m.rig.parameters) {
    if (p.key == "fill.mass_kg") continue;   // what the lab weighed in, not a rig setting
    if (p.key == "hopper.inner_width_mm") {  // a square hopper: the rig's rectangular shape
      out.push_back("hopper.shape=\"rectangular\"");
      out.push_back("hopper.width_mm=" + numberText(p.value));
      out.push_back("hopper.depth_mm=" + numberText(p.value));
      continue;
    }
    if (p.key == "hopper.inner_diameter_mm") out.push_back("hopper.shape=\"cylindrical\"");
    if (p.key == "drum.rotation_rpm") {  // the drum rig's names of the manifest's keys
      out.push_back("drum.rpm=" + numberText(p.value));
      continue;
    }
    if (p.key == "drum.fill_fraction") {
      out.push_back("fill.fraction=" + numberText(p.value));
      continue;
    }
    out.push_back(p.key + "=" + numberText(p.value));
  }
  if (m.rig.type == ingest::RigType::slump) {
    if (!m.rig.release.empty()) out.push_back("release.type=\"" + m.rig.release + "\"");
    if (!m.rig.base.empty()) out.push_back("base.type=\"" + m.rig.base + "\"");
  }
  return out;
}

RigSelection selectRig(const ingest::ExperimentManifest& m, const std::string& folder,
                       const std::string& explicit_rig, const std::string& rigs_dir) {
  RigSelection s;
  s.overrides = manifestRigOverrides(m);
  if (!explicit_rig.empty()) {
    if (!fs::is_regular_file(explicit_rig))
      GT_INPUT_ERROR((InputLocation{explicit_rig, 0, 0, "--rig"}), "no such rig description");
    s.rig_file = explicit_rig;
    s.reason = "--rig";
    return s;
  }
  const fs::path local = fs::path(folder) / "rig.toml";
  if (!folder.empty() && fs::is_regular_file(local)) {
    s.rig_file = local.string();
    s.reason = "rig.toml in the experiment folder";
    return s;
  }
  if (!m.rig.name.empty()) {
    const fs::path named = fs::path(rigs_dir) / (m.rig.name + ".toml");
    if (fs::is_regular_file(named)) {
      s.rig_file = named.string();
      s.reason = "rig.name '" + m.rig.name + "' in " + rigs_dir;
      return s;
    }
  }
  const std::string fallback = defaultRigFor(m.rig.type);
  if (fallback.empty())
    GT_INPUT_ERROR((InputLocation{m.source, 0, 0, "rig.type"}),
                   "the twin has no simulator rig for type '" + ingest::rigTypeName(m.rig.type) +
                       "' (slump, hopper and drum are supported)");
  const fs::path def = fs::path(rigs_dir) / fallback;
  if (!fs::is_regular_file(def))
    GT_INPUT_ERROR((InputLocation{m.source, 0, 0, "rig.name"}),
                   "no rig description for this recording: give --rig, put rig.toml in the "
                   "experiment folder, or install " +
                       def.string());
  s.rig_file = def.string();
  s.reason = "default for rig type '" + ingest::rigTypeName(m.rig.type) + "' in " + rigs_dir;
  return s;
}

}  // namespace graintwin::twin
