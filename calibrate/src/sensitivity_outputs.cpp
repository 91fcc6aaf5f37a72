// sensitivity.json and report.html of a sensitivity study (sensitivity_study.h).
#include <cmath>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "graintwin/calibrate/sensitivity_study.h"
#include "graintwin/compare/html_text.h"
#include "graintwin/compare/svg_plot.h"
#include "graintwin/core/number_text.h"
#include "graintwin/core/student_t.h"
#include "report_page.h"

namespace graintwin::calibrate {

namespace {

using compare::htmlEscape;
using json = nlohmann::json;

const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

json finiteOrNull(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

// One plot per observable: each parameter's response across its range (0 = low end, 1 = high
// end, the others at the centre), with the 95 % band of each mean.
std::string responsePlot(const CampaignSpec& spec, const std::vector<const SensitivityEffect*>& row,
                         int id) {
  compare::SvgPlot p;
  p.id = "plot-response-" + std::to_string(id);
  p.title = observableQuantity(row.front()->observable);
  p.x_label = "position in the parameter's range (0: low end, 1: high end)";
  p.y_label = observableQuantity(row.front()->observable) + " (" + row.front()->unit + ")";
  p.width = 520;
  p.height = 300;
  for (const SensitivityEffect* e : row) {
    const std::string colour = kColours[e->parameter % 6];
    compare::SvgSeries s{spec.parameters[e->parameter].key,
                         {0, 0.5, 1},
                         {e->low_mean, e->centre_mean, e->high_mean},
                         colour,
                         false};
    p.series.push_back(s);
    if (!(e->degrees_of_freedom > 0) || !std::isfinite(e->scatter)) continue;
    const double half = stats::studentTQuantile(0.975, e->degrees_of_freedom) * e->scatter /
                        std::sqrt(static_cast<double>(spec.replicates));
    p.bands.push_back({"95 % of the mean, " + spec.parameters[e->parameter].key,
                       {0, 0.5, 1},
                       {e->low_mean - half, e->centre_mean - half, e->high_mean - half},
                       {e->low_mean + half, e->centre_mean + half, e->high_mean + half},
                       colour});
  }
  return compare::renderSvg(p);
}

std::string effectsTable(const CampaignSpec& spec, const SensitivityResult& r) {
  std::ostringstream s;
  s << "<table id='effects'><tr><th>observable</th><th>parameter (range)</th><th>low end</th>"
       "<th>centre</th><th>high end</th><th>change</th><th>95 % interval</th>"
       "<th>relative</th><th>run-to-run sd</th><th>moves it</th></tr>";
  for (const auto& e : r.effects)
    s << "<tr" << (e.moves ? " class='moves'" : "") << "><td>"
      << htmlEscape(observableQuantity(e.observable)) << " (" << htmlEscape(e.unit) << ")</td><td>"
      << htmlEscape(spec.parameters[e.parameter].key) << " (" << numberText(e.low, 3) << " to "
      << numberText(e.high, 3) << ")</td><td>" << numberText(e.low_mean, 4) << "</td><td>"
      << numberText(e.centre_mean, 4) << "</td><td>" << numberText(e.high_mean, 4) << "</td><td>"
      << numberText(e.change, 3) << "</td><td>" << numberText(e.change_lo95, 3) << " to "
      << numberText(e.change_hi95, 3) << "</td><td>"
      << (std::isfinite(e.relative_change) ? numberText(100 * e.relative_change, 3) + " %" : "-")
      << "</td><td>" << numberText(e.scatter, 3) << "</td><td>" << (e.moves ? "yes" : "no")
      << "</td></tr>";
  s << "</table><p>change: the mean at the high end minus the mean at the low end, the other "
       "parameters at the centre; its 95 % interval from the run-to-run scatter pooled over every "
       "point (Student's t). <em>Moves it</em>: the interval excludes 0. relative: the change "
       "over the centre's value.</p>";
  return s.str();
}

std::string trendsTable(const SensitivityResult& r) {
  std::ostringstream s;
  s << "<table id='trends'><tr><th>#</th><th>the seed's trend (Grima &amp; Wypych 2011)</th>"
       "<th>here</th><th>evidence</th></tr>";
  for (const auto& t : r.trends)
    s << "<tr class='"
      << (t.status == "reproduced"   ? "ok"
          : t.status == "not tested" ? "untested"
                                     : "verdict")
      << "'><td>" << t.number << "</td><td style='text-align:left'>" << htmlEscape(t.claim)
      << "</td><td>" << htmlEscape(t.status) << "</td><td style='text-align:left'>"
      << htmlEscape(t.evidence) << "</td></tr>";
  s << "</table>";
  return s.str();
}

}  // namespace

std::string sensitivityJson(const CampaignSpec& spec, const SensitivityResult& r) {
  json params = json::array();
  for (const auto& p : spec.parameters)
    params.push_back(
        {{"key", p.key}, {"range", {p.lo, p.hi}}, {"scale", p.log ? "log" : "linear"}});
  json effects = json::array();
  for (const auto& e : r.effects)
    effects.push_back(
        {{"observable", e.observable},
         {"quantity", observableQuantity(e.observable)},
         {"unit", e.unit},
         {"parameter", spec.parameters[e.parameter].key},
         {"low", e.low},
         {"high", e.high},
         {"low_mean", finiteOrNull(e.low_mean)},
         {"centre_mean", finiteOrNull(e.centre_mean)},
         {"high_mean", finiteOrNull(e.high_mean)},
         {"change", finiteOrNull(e.change)},
         {"change_interval95", {finiteOrNull(e.change_lo95), finiteOrNull(e.change_hi95)}},
         {"relative_change", finiteOrNull(e.relative_change)},
         {"scatter_sd", finiteOrNull(e.scatter)},
         {"scatter_degrees_of_freedom", e.degrees_of_freedom},
         {"moves", e.moves}});
  json trends = json::array();
  for (const auto& t : r.trends)
    trends.push_back(
        {{"number", t.number}, {"claim", t.claim}, {"status", t.status}, {"evidence", t.evidence}});
  json runs = json::array();
  for (const auto& run : r.runs)
    runs.push_back({{"id", run.id},
                    {"values", run.values},
                    {"seed", run.seed},
                    {"status", runStatusName(run.status)}});
  const json j = {{"schema", "graintwin-sensitivity"},
                  {"schema_version", 1},
                  {"material", spec.material},
                  {"recordings", spec.recordings},
                  {"parameters", params},
                  {"seeds_per_point", spec.replicates},
                  {"effects", effects},
                  {"seed_trends", trends},
                  {"simulations", r.simulations},
                  {"simulation_wall_time_s", r.wall_time},
                  {"runs", runs}};
  return j.dump(1) + "\n";
}

std::string sensitivityReportHtml(const CampaignSpec& spec, const SensitivityResult& r) {
  std::ostringstream s;
  s << detail::reportPageHead("graintwin sensitivity", "Sensitivity study", "Material", spec,
                              "tr.moves td{font-weight:bold}.untested{color:#666}");
  s << "<br>" << sensitivityPoints(spec) << " points (the centre of the ranges, each parameter "
    << "at its two ends) x " << spec.replicates << " seeds: " << r.simulations << " simulations, "
    << numberText(r.wall_time, 4) << " s of simulation wall time</p>"
    << "<h2>The seed's trends</h2>" << trendsTable(r) << "<h2>Effects</h2>" << effectsTable(spec, r)
    << "<h2>Responses</h2>";
  std::map<std::string, std::vector<const SensitivityEffect*>> by_observable;
  for (const auto& e : r.effects) by_observable[e.observable].push_back(&e);
  int id = 0;
  for (const auto& [observable, row] : by_observable) s << responsePlot(spec, row, id++);
  s << "</body></html>\n";
  return s.str();
}

}  // namespace graintwin::calibrate
