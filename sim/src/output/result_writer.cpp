#include "graintwin/sim/output/result_writer.h"

#include <cstdio>
#include <ctime>

#include "graintwin/core/atomic_file.h"
#include "graintwin/core/error.h"
#include "graintwin/core/utc_time.h"
#include "graintwin/sim/output/def_json.h"
#include "h5_util.h"

namespace graintwin::sim {

struct ResultWriter::Impl {
  explicit Impl(const std::string& path) : file(path), h5(h5::createFile(file.tempPath())) {}
  AtomicFile file;  // declared first: destroyed after the HDF5 handles close the file
  h5::Handle h5;
  h5::Handle snapshots;
  h5::Handle walls;
  h5::Handle observables;
};

namespace {

std::string snapshotName(size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu", index);
  return name;
}

void writeMetadata(hid_t file, const SimulationDef& def, const ResultMetadata& m) {
  h5::Handle g = h5::createGroup(file, "metadata", "/metadata");
  h5::writeAttr(g, "schema", std::string(kResultSchema));
  h5::writeAttr(g, "schema_version", static_cast<std::int64_t>(kResultSchemaVersion));
  h5::writeAttr(g, "graintwin_version", std::string(GRAINTWIN_VERSION));
  h5::writeAttr(g, "created_utc", utcNow());
  h5::writeAttr(g, "config_path", m.config_path);
  h5::writeAttr(g, "config_toml", m.config_text);
  h5::writeAttr(g, "definition_json", toJson(def).dump(2));
}

void writeMaterialNames(hid_t particles, const SimulationDef& def) {
  std::vector<std::string> names;
  for (const auto& m : def.materials) names.push_back(m.name);
  h5::writeStrings(particles, "material_names", names);
}

}  // namespace

std::string utcNow() {
  return utcTimestampNow();
}

ResultWriter::ResultWriter(std::string path, const SimulationDef& def,
                           const ResultMetadata& metadata)
    : path_(std::move(path)), impl_(std::make_unique<Impl>(path_)) {
  writeMetadata(impl_->h5, def, metadata);
  h5::Handle particles = h5::createGroup(impl_->h5, "particles", "/particles");
  writeMaterialNames(particles, def);
  impl_->snapshots = h5::createGroup(particles, "snapshots", "/particles/snapshots");
  impl_->walls = h5::createGroup(impl_->h5, "walls", "/walls");
  impl_->observables = h5::createGroup(impl_->h5, "observables", "/observables");
}

ResultWriter::~ResultWriter() = default;

const std::string& ResultWriter::tempPath() const {
  return impl_->file.tempPath();
}

void ResultWriter::writeSnapshot(const Snapshot& s, std::int64_t step) {
  GT_ASSERT(impl_);
  const std::string name = snapshotName(snapshots_);
  h5::Handle g = h5::createGroup(impl_->snapshots, name, "/particles/snapshots/" + name);
  h5::writeAttr(g, "time_s", s.time);
  h5::writeAttr(g, "step", step);
  h5::writeAttr(g, "count", static_cast<std::int64_t>(s.id.size()));
  h5::writeInt64s(g, "id", s.id, "-");
  h5::writeVectors(g, "position", s.position, "m");
  h5::writeVectors(g, "velocity", s.velocity, "m/s");
  h5::writeVectors(g, "angular_velocity", s.omega, "rad/s");
  h5::writeDoubles(g, "radius", s.radius, "m");
  h5::writeInt32s(g, "material", s.material, "-");
  ++snapshots_;
  H5Fflush(impl_->h5, H5F_SCOPE_GLOBAL);
}

void ResultWriter::writeWalls(const std::vector<WallForceHistory>& histories,
                              const SimulationDef& def) {
  GT_ASSERT(impl_);
  GT_ASSERT(histories.size() == def.walls.size() + def.meshes.size());
  for (size_t w = 0; w < histories.size(); ++w) {
    const WallForceHistory& h = histories[w];
    const bool mesh = w >= def.walls.size();
    h5::Handle g = h5::createGroup(impl_->walls, h.name, "/walls/" + h.name);
    h5::writeAttr(g, "index", static_cast<std::int64_t>(w));
    h5::writeAttr(g, "type",
                  mesh ? std::string("mesh") : toJson(def.walls[w])["type"].get<std::string>());
    h5::writeAttr(g, "material",
                  mesh ? def.meshes[w - def.walls.size()].material : def.walls[w].material);
    h5::writeAttr(
        g, "definition_json",
        mesh ? toJson(def.meshes[w - def.walls.size()]).dump() : toJson(def.walls[w]).dump());
    h5::writeDoubles(g, "time", h.time, "s");
    h5::writeVectors(g, "force", h.force, "N");
    h5::writeVectors(g, "torque", h.torque, "N m");
  }
}

void ResultWriter::writeObservable(const std::string& key, double value, const std::string& unit,
                                   const std::map<std::string, double>& attributes) {
  GT_ASSERT(impl_);
  h5::writeScalar(impl_->observables, key, value, unit);
  if (attributes.empty()) return;
  h5::Handle set(H5Dopen2(impl_->observables, key.c_str(), H5P_DEFAULT), H5Dclose);
  for (const auto& [name, v] : attributes) h5::writeAttr(set, name, v);
}

void ResultWriter::writeObservable(const TimeSeries& series) {
  GT_ASSERT(impl_);
  h5::Handle g = h5::createGroup(impl_->observables, series.name, "/observables/" + series.name);
  h5::writeAttr(g, "kind", std::string("time_series"));
  h5::writeDoubles(g, "time", series.time, "s");
  h5::writeDoubles(g, "value", series.value, series.unit);
}

void ResultWriter::writeRun(const RunSummary& s) {
  GT_ASSERT(impl_);
  h5::Handle g = h5::createGroup(impl_->h5, "run", "/run");
  h5::writeAttr(g, "summary_json", toJson(s).dump(2));
  h5::writeAttr(g, "stop_reason", std::string(runStopName(s.stop)));
  h5::writeAttr(g, "message", s.message);
  h5::writeAttr(g, "particles", static_cast<std::int64_t>(s.particles));
  h5::writeAttr(g, "steps", s.steps);
  h5::writeAttr(g, "simulated_time_s", s.simulated_time);
  h5::writeAttr(g, "wall_time_s", s.wall_time);
  h5::writeAttr(g, "threads", static_cast<std::int64_t>(s.threads));
  h5::writeAttr(g, "kinetic_energy_j", s.kinetic_energy);
  h5::writeAttr(g, "contacts", static_cast<std::int64_t>(s.contacts));
  h5::writeAttr(g, "neighbor_list_builds", static_cast<std::int64_t>(s.neighbor_list_builds));
  h5::writeAttr(g, "suggested_dt_s", s.advice.suggested_dt);
}

void ResultWriter::close() {
  GT_ASSERT(impl_);
  impl_->snapshots.reset();
  impl_->walls.reset();
  impl_->observables.reset();
  if (impl_->h5.reset() < 0)
    throw Error("HDF5: cannot close " + impl_->file.tempPath(), GT_CODE_LOCATION);
  impl_->file.commit();
  impl_.reset();
}

}  // namespace graintwin::sim
