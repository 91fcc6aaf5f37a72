// The three sides of a slump twin as compare's Observables: the recording measured by vision,
// the simulation measured from its particles (the rig's own measurement), and the simulation
// rendered through the recording's camera and measured by the same vision pipeline.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "graintwin/compare/observables.h"
#include "graintwin/sim/rigs/rig_file.h"
#include "graintwin/sim/rigs/slump_run.h"
#include "graintwin/twin/experiment_source.h"
#include "graintwin/vision/pile_image.h"

namespace graintwin::twin {

// The recording's provenance: source, synthetic or lab, inputs with their SHA-256, the
// manifest's experiment and rig facts.
compare::Provenance experimentProvenance(const ExperimentSource& experiment);

// What made a simulation: rig and material files, the overrides, the main coefficients.
void addRunInputs(compare::Provenance& provenance, const std::string& rig_path,
                  const std::string& material_path, const std::vector<std::string>& overrides,
                  const sim::rigs::MaterialSet& material);

// PNG bytes of an 8-bit BGR image (Error when encoding fails).
std::string encodePng(const cv::Mat& image);

// Pile data of a vision measurement: profile, height, base width, flank angles with their fit
// standard errors, each profile sample's uncertainty one pixel at the image's scale.
compare::PileData visionPileData(const vision::PileImageResult& r, double px_per_m,
                                 const FlankWindow& window);

// The experiment: vision on the last frame, bulk density = the material file's lab value
// (loose_bulk_density_kg_m3; a slump recording does not weigh its fill), column_failed against
// the manifest's fill height.
compare::Observables experimentObservables(const ExperimentSource& e,
                                           const vision::PileImageResult& last,
                                           const sim::rigs::SlumpInputs& inputs);

// The simulation measured from its particles (rig file, material, overrides and the run's facts
// in the provenance).
compare::Observables simulationObservables(const sim::rigs::SlumpOutcome& o,
                                           const sim::rigs::SlumpInputs& inputs);

// The simulation rendered and measured by vision (bulk density and column_failed are the rig's:
// vision does not see them in the rendering).
compare::Observables renderedObservables(const vision::PileImageResult& r, double px_per_m,
                                         const sim::rigs::SlumpOutcome& o,
                                         const sim::rigs::SlumpInputs& inputs);

}  // namespace graintwin::twin
