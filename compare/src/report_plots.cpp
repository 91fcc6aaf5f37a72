// The report's plots: profile overlays and the force-time overlay.
#include <algorithm>

#include "graintwin/compare/html_text.h"
#include "graintwin/compare/resample.h"
#include "graintwin/compare/svg_plot.h"
#include "report_sections.h"

namespace graintwin::compare::detail {
namespace {

constexpr const char* kExperimentColour = "#1f77b4";
constexpr const char* kSimulationColour = "#d62728";
constexpr const char* kRenderedColour = "#2ca02c";
constexpr const char* kDifferenceColour = "#555555";
constexpr size_t kMaxPoints = 4000;  // per series: more adds bytes, not detail, at 640 px

// x, y scaled, every k-th point so that at most kMaxPoints remain (the last one kept).
SvgSeries series(const std::string& label, const std::vector<double>& x,
                 const std::vector<double>& y, double sx, double sy, const char* colour,
                 bool dashed) {
  SvgSeries s;
  s.label = label;
  s.colour = colour;
  s.dashed = dashed;
  const size_t n = std::min(x.size(), y.size());
  const size_t stride = std::max<size_t>(1, (n + kMaxPoints - 1) / kMaxPoints);
  for (size_t i = 0; i < n; i += stride) {
    s.x.push_back(x[i] * sx);
    s.y.push_back(y[i] * sy);
  }
  if (n > 0 && (n - 1) % stride != 0) {
    s.x.push_back(x[n - 1] * sx);
    s.y.push_back(y[n - 1] * sy);
  }
  return s;
}

// The simulation's legend text: its label, with replicates "(mean of N replicates)".
std::string simulationLabel(const Comparison& c) {
  return c.replicates > 1
             ? c.simulation.label + " (mean of " + std::to_string(c.replicates) + " replicates)"
             : c.simulation.label;
}

// The replicates' min-max band, x shifted by `x_shift` and scaled.
SvgBand bandOf(const ReplicateBand& b, double x_shift, double sx, double sy) {
  SvgBand out;
  out.label = "simulation, min-max of " + std::to_string(b.replicates) + " replicates";
  out.colour = kSimulationColour;
  const size_t stride = std::max<size_t>(1, (b.x.size() + kMaxPoints - 1) / kMaxPoints);
  for (size_t i = 0; i < b.x.size(); i += stride) {
    out.x.push_back((b.x[i] + x_shift) * sx);
    out.low.push_back(b.low[i] * sy);
    out.high.push_back(b.high[i] * sy);
  }
  return out;
}

// `rendered`: the rendered simulation's pile of the same kind, drawn as a third line; `band`:
// the replicates' profiles.
std::string profilePlot(const std::string& id, const std::string& what, const ProfileAlignment& a,
                        const Comparison& c, const PileData* rendered,
                        const std::optional<ReplicateBand>& band) {
  SvgPlot p;
  p.id = id;
  p.title = what + " profile, both centred on their pile axes";
  p.x_label = "x from the pile axis (mm)";
  p.y_label = "height above the base (mm)";
  p.equal_aspect = true;
  p.width = 760;
  p.height = 360;
  p.series.push_back(series(c.experiment.label, a.experiment_centred.x, a.experiment_centred.h, 1e3,
                            1e3, kExperimentColour, false));
  p.series.push_back(series(simulationLabel(c), a.simulation_centred.x, a.simulation_centred.h, 1e3,
                            1e3, kSimulationColour, true));
  if (band) p.bands.push_back(bandOf(*band, 0, 1e3, 1e3));
  if (rendered && rendered->profile) {  // the vision method's view of the same simulation
    const PileProfile r = centredOnAxis(*rendered->profile);
    p.series.push_back(
        series(c.simulation_rendered->label, r.x, r.h, 1e3, 1e3, kRenderedColour, true));
  }
  return renderSvg(p);
}

std::string forcePlot(const Comparison& c) {
  const ForceAlignment& a = *c.force;
  const TimeSeries& e = *c.experiment.hopper->force_time;
  const TimeSeries s = shiftedInTime(*c.simulation.hopper->force_time, a.shift);
  SvgPlot p;
  p.id = "plot-force";
  p.title = "Platform force, simulation shifted by " + number(a.shift) + " s (" +
            (a.chosen.empty() ? std::string("no shift") : a.chosen) + ")";
  p.x_label = "time after the experiment's gate opening (s)";
  p.y_label = "platform force (N)";
  p.width = 760;
  p.series.push_back(series(c.experiment.label, e.time, e.value, 1, 1, kExperimentColour, false));
  p.series.push_back(series(simulationLabel(c), s.time, s.value, 1, 1, kSimulationColour, true));
  if (c.force_band) p.bands.push_back(bandOf(*c.force_band, a.shift, 1, 1));
  return renderSvg(p);
}

// Simulation minus experiment where the metrics were computed (a profile's common support, the
// force's aligned window), next to its overlay.
std::string differencePlot(const std::string& id, const std::string& title,
                           const std::string& x_label, const std::string& y_label,
                           const std::vector<double>& x, const std::vector<double>& e,
                           const std::vector<double>& s, double sx, double sy) {
  std::vector<double> d(x.size());
  for (size_t i = 0; i < x.size(); ++i) d[i] = s[i] - e[i];
  SvgPlot p;
  p.id = id;
  p.title = title;
  p.x_label = x_label;
  p.y_label = y_label;
  p.width = 760;
  p.height = 220;
  p.series.push_back(series("simulation - experiment", x, d, sx, sy, kDifferenceColour, false));
  return renderSvg(p);
}

std::string profileDifference(const std::string& id, const ProfileAlignment& a) {
  return differencePlot(id, "Profile difference over the common support",
                        "x from the pile axis (mm)", "h_sim - h_exp (mm)", a.x, a.h_experiment,
                        a.h_simulation, 1e3, 1e3);
}

}  // namespace

// The drum's free surfaces in the drum frame: the photo's, the rendered simulation's and the
// particles' own (dashed), same scale on both axes.
std::string drumSurfacePlot(const Comparison& c) {
  SvgPlot plot;
  plot.id = "plot-drum-surface";
  plot.title = "Drum free surface (time-averaged)";
  plot.x_label = "x from the drum axis (mm)";
  plot.y_label = "h above the drum axis (mm)";
  plot.equal_aspect = true;
  auto add = [&](const Observables& side, const char* label, const char* colour, bool dashed) {
    if (!side.drum || side.drum->surface_x.empty()) return;
    SvgSeries s{label, {}, {}, colour, dashed};
    for (size_t k = 0; k < side.drum->surface_x.size(); ++k) {
      s.x.push_back(side.drum->surface_x[k] * 1e3);
      s.y.push_back(side.drum->surface_h[k] * 1e3);
    }
    plot.series.push_back(s);
  };
  add(c.experiment, "experiment (photo)", "#d62728", false);
  add(c.simulation, "simulation (rendered + vision)", "#1f77b4", false);
  if (c.simulation_rendered) add(*c.simulation_rendered, "simulation (particles)", "#2ca02c", true);
  return plot.series.empty() ? "" : renderSvg(plot);
}

std::string plotsSection(const Comparison& c) {
  std::string h = "<h2>Overlays</h2>\n<div id='plots'>\n";
  bool any = false;
  if (c.experiment.drum && c.simulation.drum) {
    h += drumSurfacePlot(c);
    any = true;
  }
  const Observables* r = c.simulation_rendered ? &*c.simulation_rendered : nullptr;
  if (c.pile && c.pile->valid) {
    h += profilePlot("plot-profile", "Pile", *c.pile, c, r && r->pile ? &*r->pile : nullptr,
                     c.pile_band);
    h += profileDifference("plot-profile-difference", *c.pile);
    any = true;
  }
  if (c.pile_below && c.pile_below->valid) {
    const PileData* below =
        r && r->hopper && r->hopper->pile_below ? &*r->hopper->pile_below : nullptr;
    h += profilePlot("plot-profile-below", "Pile below the hopper", *c.pile_below, c, below,
                     c.pile_below_band);
    h += profileDifference("plot-profile-below-difference", *c.pile_below);
    any = true;
  }
  if (c.force) {
    h += forcePlot(c);
    if (c.force->base.count >= 2)
      h += differencePlot("plot-force-difference", "Force difference over the aligned window",
                          "time after the experiment's gate opening (s)", "F_sim - F_exp (N)",
                          c.force->experiment_aligned.time, c.force->experiment_aligned.value,
                          c.force->simulation_aligned.value, 1, 1);
    any = true;
  }
  if (!any) h += "<p>No profile, drum surface or force signal on both sides.</p>\n";
  return h + "</div>\n";
}

}  // namespace graintwin::compare::detail
