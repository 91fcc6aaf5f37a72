// `graintwin twin` on a rotating-drum recording (docs/twin.md, "Drum"):
//  1. the recording's time-averaged image: vision finds the drum circle (or takes
//     camera.origin_px with the manifest's diameter at the camera's scale), the free surface,
//     the dynamic angle, the S-shape thirds and the occupied share of the window (the fill,
//     when the manifest gives none) and which side the powder is raised on (the direction of
//     rotation);
//  2. the drum rig (rig_selection.h: rig.name, else drum-84mm.toml) runs at the recording's
//     speed and fill, each replicate rendering its window's samples through the camera
//     (drum_view.h) and averaging them as the camera does;
//  3. the averaged rendering goes through the same vision measurement, and compare computes the
//     drum metrics (drum_metrics.h) against the photo; the rig's own particle measurement is the
//     vision error's reference;
//  4. report.html (photo and simulation side by side, the two surfaces overlaid, the difference
//     image), metrics.json and figures/.
#pragma once

#include "graintwin/twin/experiment_source.h"
#include "graintwin/twin/twin_run.h"

namespace graintwin::twin {

// Throws InputError for a recording or rig the drum twin cannot use.
TwinResult runDrumTwin(const TwinOptions& options, const ExperimentSource& experiment);

}  // namespace graintwin::twin
