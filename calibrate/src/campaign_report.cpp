// report.html of a campaign: one self-contained page (inline SVG, no scripts).
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "graintwin/calibrate/campaign_outputs.h"
#include "graintwin/calibrate/objective.h"
#include "graintwin/compare/html_text.h"
#include "graintwin/compare/svg_plot.h"
#include "graintwin/core/number_text.h"
#include "report_page.h"

namespace graintwin::calibrate {

namespace {

using compare::htmlEscape;

const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

std::string convergencePlot(const CampaignResult& r) {
  compare::SvgSeries best{"best misfit so far", {}, {}, kColours[0], false};
  compare::SvgSeries each{"misfit of the run", {}, {}, "#999999", true};
  double so_far = INFINITY;
  for (size_t i = 0; i < r.runs.size(); ++i) {
    if (!std::isfinite(r.misfit[i])) continue;
    so_far = std::min(so_far, r.misfit[i]);
    best.x.push_back(static_cast<double>(i));
    best.y.push_back(std::log10(so_far + 1));
    each.x.push_back(static_cast<double>(i));
    each.y.push_back(std::log10(r.misfit[i] + 1));
  }
  if (best.x.empty()) return "<p>No finished run.</p>";
  compare::SvgPlot p;
  p.id = "plot-convergence";
  p.title = "Convergence";
  p.x_label = "run (in proposal order)";
  p.y_label = "log10(1 + misfit), misfit = chi-square";
  p.series = {each, best};
  return compare::renderSvg(p);
}

std::string tracePlot(const CampaignSpec& spec, const CampaignResult& r, size_t k) {
  compare::SvgSeries s{spec.parameters[k].key, {}, {}, kColours[k % 6], false};
  for (const auto& run : r.runs) {
    s.x.push_back(run.id);
    s.y.push_back(run.values[k]);
  }
  compare::SvgSeries est{"posterior median",
                         {0, static_cast<double>(r.runs.size() - 1)},
                         {r.posterior.parameters[k].median, r.posterior.parameters[k].median},
                         "#000000",
                         true};
  compare::SvgPlot p;
  p.id = "plot-trace-" + std::to_string(k);
  p.title = "Trace of " + spec.parameters[k].key;
  p.x_label = "run";
  p.y_label = spec.parameters[k].key;
  p.width = 480;
  p.height = 260;
  p.series = {s, est};
  return compare::renderSvg(p);
}

// Posterior draws of parameters (a, b) as dots over their ranges, the runs as circles.
std::string pairMap(const CampaignSpec& spec, const CampaignResult& r, size_t a, size_t b) {
  const double w = 300, h = 300, m = 40;
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' id='plot-pair-" << a << "-" << b << "' width='"
    << w + m << "' height='" << h + m << "'><rect x='" << m << "' y='0' width='" << w
    << "' height='" << h << "' fill='none' stroke='#444'/>";
  const auto& samples = r.posterior.samplesUnit;
  const Eigen::Index step = std::max<Eigen::Index>(1, samples.rows() / 600);
  for (Eigen::Index i = 0; i < samples.rows(); i += step)
    s << "<circle cx='" << numberText(m + w * samples(i, static_cast<Eigen::Index>(a)), 5)
      << "' cy='" << numberText(h * (1 - samples(i, static_cast<Eigen::Index>(b))), 5)
      << "' r='1.2' fill='#1f77b4' fill-opacity='0.35'/>";
  for (const auto& run : r.runs)
    s << "<circle cx='" << numberText(m + w * run.unit[a], 5) << "' cy='"
      << numberText(h * (1 - run.unit[b]), 5) << "' r='3' fill='none' stroke='#d62728'/>";
  const auto& pa = spec.parameters[a];
  const auto& pb = spec.parameters[b];
  s << "<text x='" << m << "' y='" << h + 15 << "' font-size='11'>" << numberText(pa.lo, 4)
    << "</text>"
    << "<text x='" << m + w << "' y='" << h + 15 << "' font-size='11' text-anchor='end'>"
    << numberText(pa.hi, 4) << "</text><text x='" << m + w / 2 << "' y='" << h + 32
    << "' font-size='12' text-anchor='middle'>" << htmlEscape(pa.key) << (pa.log ? " (log)" : "")
    << "</text><text x='" << m - 4 << "' y='" << h << "' font-size='11' text-anchor='end'>"
    << numberText(pb.lo, 4) << "</text><text x='" << m - 4
    << "' y='12' font-size='11' text-anchor='end'>" << numberText(pb.hi, 4)
    << "</text><text transform='translate(12," << h / 2 << ") rotate(-90)' font-size='12' "
    << "text-anchor='middle'>" << htmlEscape(pb.key) << (pb.log ? " (log)" : "") << "</text></svg>";
  return s.str();
}

std::string parameterTable(const CampaignSpec& spec, const CampaignResult& r) {
  std::ostringstream s;
  s << "<table id='parameters'><tr><th>parameter</th><th>range</th><th>estimate (median)</th>"
       "<th>95 % interval</th></tr>";
  for (size_t k = 0; k < spec.parameters.size(); ++k) {
    const auto& p = spec.parameters[k];
    const auto& e = r.posterior.parameters[k];
    s << "<tr><td>" << htmlEscape(p.key) << "</td><td>" << numberText(p.lo, 4) << " to "
      << numberText(p.hi, 4) << (p.log ? " (log)" : "") << "</td><td>" << numberText(e.median, 4)
      << "</td><td>[" << numberText(e.lo95, 4) << ", " << numberText(e.hi95, 4) << "]</td></tr>";
  }
  s << "</table>";
  if (spec.parameters.size() > 1) {
    s << "<p>Posterior correlations:</p><table id='correlations'><tr><th></th>";
    for (const auto& p : spec.parameters) s << "<th>" << htmlEscape(p.key) << "</th>";
    s << "</tr>";
    for (size_t i = 0; i < spec.parameters.size(); ++i) {
      s << "<tr><th>" << htmlEscape(spec.parameters[i].key) << "</th>";
      for (size_t j = 0; j < spec.parameters.size(); ++j)
        s << "<td>"
          << numberText(r.posterior.correlation(static_cast<Eigen::Index>(i),
                                                static_cast<Eigen::Index>(j)),
                        3)
          << "</td>";
      s << "</tr>";
    }
    s << "</table>";
  }
  return s.str();
}

std::string sensitivityTable(const CampaignSpec& spec, const CampaignResult& r) {
  std::ostringstream s;
  s << "<table id='sensitivities'><tr><th>observable</th><th>recording value</th>"
       "<th>measurement sd</th><th>run-to-run sd</th>";
  for (const auto& p : spec.parameters) s << "<th>d/d " << htmlEscape(p.key) << "</th>";
  s << "</tr>";
  for (size_t i = 0; i < r.targets.size(); ++i) {
    const auto& t = r.targets[i];
    s << "<tr><td>" << htmlEscape(t.name) << "</td><td>" << numberText(t.value, 4) << "</td><td>"
      << numberText(t.measurementSd, 4) << "</td><td>" << numberText(t.scatterSd, 4) << "</td>";
    for (size_t k = 0; k < spec.parameters.size(); ++k)
      s << "<td>"
        << (i < static_cast<size_t>(r.sensitivities.jacobian.rows())
                ? numberText(r.sensitivities.jacobian(static_cast<Eigen::Index>(i),
                                                      static_cast<Eigen::Index>(k)),
                             3)
                : std::string("-"))
        << "</td>";
    s << "</tr>";
  }
  s << "</table><p>Sensitivities: the change of the observable over each parameter's whole "
       "range, in units of its total uncertainty (measurement and run-to-run scatter), at the "
       "estimate. Above 1: the observable resolves the parameter.</p>";
  return s.str();
}

// Each observable of each recording: the recording, the twin of the start material and of the
// calibrated one, and how far each is in units of the observable's sigma.
std::string beforeAfterTable(const CampaignSpec& spec, const CampaignResult& r,
                             const TwinLinks& twins) {
  std::ostringstream s;
  s << "<table id='before-after'><tr><th>observable</th><th>recording</th><th>start</th>"
       "<th>calibrated</th><th>|difference| / sigma: start</th><th>calibrated</th></tr>";
  const auto names = recordingNames(spec.recordings);
  for (const auto& t : r.targets)
    for (size_t k = 0; k < names.size(); ++k) {
      const std::string prefix = names[k] + ".";
      if (t.name.rfind(prefix, 0) != 0 || k >= twins.before_values.size() ||
          k >= twins.after_values.size())
        continue;
      const std::string key = t.name.substr(prefix.size());
      const auto b = twins.before_values[k].values.find(key);
      const auto a = twins.after_values[k].values.find(key);
      if (b == twins.before_values[k].values.end() || a == twins.after_values[k].values.end())
        continue;
      const double sigma = std::sqrt(totalVariance(t));
      s << "<tr><td>" << htmlEscape(t.name) << " (" << htmlEscape(a->second.unit) << ")</td><td>"
        << numberText(t.value, 4) << "</td><td>" << numberText(b->second.simulation, 4)
        << "</td><td>" << numberText(a->second.simulation, 4) << "</td><td>"
        << numberText(std::abs(b->second.simulation - t.value) / sigma, 3) << "</td><td>"
        << numberText(std::abs(a->second.simulation - t.value) / sigma, 3) << "</td></tr>";
    }
  s << "</table><p>sigma: the measurement uncertainty and the run-to-run scatter combined. "
       "One twin each: a difference below about 2 sigma is within the scatter.</p>";
  return s.str();
}

compare::SvgSeries profileSeries(const std::string& label, const PileProfile& p,
                                 const std::string& colour, bool dashed) {
  compare::SvgSeries s{label, {}, {}, colour, dashed};
  for (size_t i = 0; i < p.size(); ++i) {
    s.x.push_back(p.x[i] * 1e3);
    s.y.push_back(p.h[i] * 1e3);
  }
  return s;
}

compare::SvgSeries forceSeries(const std::string& label, const TimeSeries& f,
                               const std::string& colour, bool dashed) {
  return {label, f.time, f.value, colour, dashed};
}

// One overlay plot: the recording's curve, the start material's twin (dashed), the calibrated.
template <typename Curve, typename ToSeries>
std::string overlayPlot(const std::string& id, const std::string& title, const std::string& x_label,
                        const std::string& y_label, const std::optional<Curve>& recording,
                        const std::optional<Curve>& start, const std::optional<Curve>& calibrated,
                        ToSeries series) {
  if (!recording) return "";
  compare::SvgPlot p;
  p.id = id;
  p.title = title;
  p.x_label = x_label;
  p.y_label = y_label;
  p.series.push_back(series("recording", *recording, "#000000", false));
  if (start) p.series.push_back(series("start material", *start, "#999999", true));
  if (calibrated) p.series.push_back(series("calibrated", *calibrated, kColours[1], false));
  return compare::renderSvg(p);
}

// Recording k's curves: the recording, the start material's twin and the calibrated one's.
std::string overlays(const CampaignSpec& spec, const TwinLinks& twins, size_t k) {
  const TwinCurves none;
  const TwinCurves& before = k < twins.before_curves.size() ? twins.before_curves[k] : none;
  const TwinCurves& after = k < twins.after_curves.size() ? twins.after_curves[k] : none;
  const std::string name = recordingNames(spec.recordings)[k];
  const std::string n = std::to_string(k);
  return overlayPlot(
             "overlay-profile-" + n, name + ": pile profile", "x from the pile axis (mm)",
             "height (mm)",
             after.experiment_profile ? after.experiment_profile : before.experiment_profile,
             before.simulation_profile, after.simulation_profile, profileSeries) +
         overlayPlot("overlay-force-" + n, name + ": platform force",
                     "time on the recording's clock (s)", "force (N)",
                     after.experiment_force ? after.experiment_force : before.experiment_force,
                     before.simulation_force, after.simulation_force, forceSeries);
}

}  // namespace

std::string calibrationReportHtml(const CampaignSpec& spec, const CampaignResult& r,
                                  const TwinLinks& twins) {
  std::ostringstream s;
  s << detail::reportPageHead("graintwin calibration", "Calibration", "Start material", spec);
  s << "<br>" << r.simulations << " simulations (" << r.runs.size() << " parameter sets), "
    << numberText(r.wall_time, 4)
    << " s of simulation wall time; ended: " << htmlEscape(r.end_reason) << "</p><h2>Estimate</h2>"
    << parameterTable(spec, r) << "<h2 id='identifiability'>"
    << "Identifiability</h2>";
  if (r.verdicts.empty())
    s << "<p class='ok'>Every parameter is pinned down by these recordings.</p>";
  for (const auto& v : r.verdicts) s << "<p class='verdict'>" << htmlEscape(v.text) << "</p>";
  s << "<h2>Convergence</h2>" << convergencePlot(r) << "<h2>Traces</h2>";
  for (size_t k = 0; k < spec.parameters.size(); ++k) s << tracePlot(spec, r, k);
  if (spec.parameters.size() > 1) {
    s << "<h2>Posterior maps</h2><p>Dots: posterior draws; circles: the runs.</p>";
    for (size_t a = 0; a < spec.parameters.size(); ++a)
      for (size_t b = a + 1; b < spec.parameters.size(); ++b) s << pairMap(spec, r, a, b);
  }
  s << "<h2>Sensitivities</h2>" << sensitivityTable(spec, r);
  if (!twins.after.empty()) {
    s << "<h2>Twins before and after</h2><table id='twins'><tr><th>recording</th><th>start "
         "material</th><th>calibrated material</th></tr>";
    for (size_t k = 0; k < twins.after.size(); ++k)
      s << "<tr><td>" << htmlEscape(spec.recordings[k]) << "</td><td><a href='"
        << htmlEscape(k < twins.before.size() ? twins.before[k] : "") << "'>report</a></td><td>"
        << "<a href='" << htmlEscape(twins.after[k]) << "'>report</a></td></tr>";
    s << "</table>" << beforeAfterTable(spec, r, twins)
      << "<h3>Overlays</h3><p>Each recording against the twin of the start material (dashed) "
         "and of the calibrated one, one seed each.</p>";
    for (size_t k = 0; k < spec.recordings.size(); ++k) s << overlays(spec, twins, k);
  }
  s << "</body></html>\n";
  return s.str();
}

}  // namespace graintwin::calibrate
