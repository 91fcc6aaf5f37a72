#include "graintwin/twin/side_observables.h"

#include <filesystem>
#include <sstream>

#include "graintwin/imageio/image_codec.h"

#include "graintwin/core/error.h"

#include "graintwin/core/number_text.h"

#ifndef GRAINTWIN_VERSION
#define GRAINTWIN_VERSION "unknown"
#endif

namespace graintwin::twin {

namespace {

compare::Quantity quantity(double value, double uncertainty) {
  return {value, uncertainty > 0 ? std::optional<double>(uncertainty) : std::nullopt};
}

// Rig file, material file, overrides: what made the simulation, and the run's facts.
void addSimulationProvenance(compare::Provenance& p, const sim::rigs::SlumpInputs& in,
                             const sim::rigs::SlumpOutcome& o) {
  addRunInputs(p, in.rig_path, in.material_path, in.overrides, in.material);
  p.parameters.push_back({"particles", std::to_string(o.particles)});
  p.parameters.push_back({"release_time_s", numberText(o.release_time, 6)});
  p.parameters.push_back({"end_time_s", numberText(o.end_time, 6)});
  p.parameters.push_back({"fill_at_rest", o.fill_at_rest ? "yes" : "no"});
  p.parameters.push_back({"slump_at_rest", o.slump_at_rest ? "yes" : "no"});
}

// A recording made by graintwin make-synthetic says so in experiment.operator.
bool isSynthetic(const ingest::ExperimentManifest& m) {
  return m.operator_name.find("synthetic") != std::string::npos;
}

void addRigFacts(compare::PileData& d, const sim::rigs::SlumpOutcome& o) {
  d.bulk_density = compare::Quantity{o.fill.density, std::nullopt};
  d.column_failed = o.column_failed;
}

}  // namespace

void addRunInputs(compare::Provenance& p, const std::string& rig_path,
                  const std::string& material_path, const std::vector<std::string>& overrides,
                  const sim::rigs::MaterialSet& material) {
  p.source = rig_path + " + " + material_path;
  p.version = GRAINTWIN_VERSION;
  p.parameters.push_back({"rig", rig_path});
  p.parameters.push_back({"material", material_path});
  for (const auto& ov : overrides) p.parameters.push_back({"override", ov});
  p.parameters.push_back({"mu_s", numberText(material.particle_particle.static_friction, 6)});
  p.parameters.push_back({"mu_r", numberText(material.particle_particle.rolling_friction, 6)});
  p.parameters.push_back({"restitution", numberText(material.particle_particle.restitution, 6)});
}

std::string encodePng(const cv::Mat& image) {
  const std::vector<unsigned char> buf = imageio::encodeImage(".png", image);
  return std::string(buf.begin(), buf.end());
}

compare::PileData visionPileData(const vision::PileImageResult& r, double px_per_m,
                                 const FlankWindow& window) {
  compare::PileData d = compare::pileDataFromProfile(r.profile, window);
  const double pixel = px_per_m > 0 ? 1.0 / px_per_m : 0;  // m
  d.profile_height_uncertainty = pixel;
  if (d.pile_height) d.pile_height->uncertainty = pixel;
  if (d.base_diameter) d.base_diameter->uncertainty = pixel;
  return d;
}

compare::Provenance experimentProvenance(const ExperimentSource& e) {
  compare::Provenance p;
  const ingest::ExperimentManifest& m = e.record.manifest;
  p.source = e.path;
  p.kind = !isSynthetic(m) ? "lab recording"
           : m.rig.type == ingest::RigType::hopper
               ? "synthetic recording (simulator + load-cell model)"
               : "synthetic recording (simulator + renderer)";
  p.version = e.record.graintwin_version;
  for (const auto& in_file : e.record.inputs)
    p.hashes.push_back({in_file.role + ": " + in_file.path, in_file.sha256});
  p.parameters.push_back({"experiment id", m.id});
  p.parameters.push_back({"date", m.date});
  p.parameters.push_back({"rig", ingest::rigTypeName(m.rig.type) + " " + m.rig.name});
  for (const auto& rp : m.rig.parameters)
    p.parameters.push_back({"rig." + rp.key, numberText(rp.value, 6) + " " + rp.unit});
  p.parameters.push_back({"material", m.material.name});
  p.segmentation = e.segmentation.method;
  p.segmentation_reason = e.segmentation.reason;
  return p;
}

compare::Observables experimentObservables(const ExperimentSource& e,
                                           const vision::PileImageResult& last,
                                           const sim::rigs::SlumpInputs& in) {
  compare::Observables obs;
  obs.label = "experiment";
  const ingest::ExperimentManifest& m = e.record.manifest;
  obs.provenance = experimentProvenance(e);
  const double px_per_m = e.camera.mapping.pxPerMetreAt({0, 0});
  compare::PileData d = visionPileData(last, px_per_m, in.rig.window);
  // A lab does not weigh a slump fill in the manifest: the material file's measured loose
  // bulk density stands for it. A synthetic recording has no lab value.
  if (in.material.loose_bulk_density > 0 && !isSynthetic(m))
    d.bulk_density = quantity(in.material.loose_bulk_density, 0);
  if (m.rig.fill_height > 0)
    d.column_failed = last.observables.pile_height < in.rig.failed_fraction * m.rig.fill_height;
  obs.pile = d;
  return obs;
}

compare::Observables simulationObservables(const sim::rigs::SlumpOutcome& o,
                                           const sim::rigs::SlumpInputs& in) {
  compare::Observables obs;
  obs.label = "simulation";
  obs.provenance.kind = "simulation (particles)";
  addSimulationProvenance(obs.provenance, in, o);
  compare::PileData d = compare::pileDataFromProfile(o.pile.profile, in.rig.window);
  addRigFacts(d, o);
  obs.pile = d;
  return obs;
}

compare::Observables renderedObservables(const vision::PileImageResult& r, double px_per_m,
                                         const sim::rigs::SlumpOutcome& o,
                                         const sim::rigs::SlumpInputs& in) {
  compare::Observables obs;
  obs.label = "simulation (rendered + vision)";
  obs.provenance.kind = "simulation (rendered + vision)";
  addSimulationProvenance(obs.provenance, in, o);
  compare::PileData d = visionPileData(r, px_per_m, in.rig.window);
  addRigFacts(d, o);
  obs.pile = d;
  return obs;
}

}  // namespace graintwin::twin
