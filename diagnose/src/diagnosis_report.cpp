// report.html of a diagnosis: one self-contained page (inline SVG, no scripts): the verdict,
// the gap before and after, the residuals per recording and observable (a figure and a table),
// the twins' overlays before and after, every round's test, signature and candidates.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "graintwin/compare/html_text.h"
#include "graintwin/compare/svg_plot.h"
#include "graintwin/diagnose/diagnosis_outputs.h"
#include "number_words.h"

namespace graintwin::diagnose {

namespace {

namespace fs = std::filesystem;
using compare::htmlEscape;

// Bars of z per observable: before (grey) and after (blue), the +-2 sigma band dashed.
std::string residualPlot(const std::vector<Residual>& before, const std::vector<Residual>& after) {
  std::map<std::string, double> after_z;
  for (const auto& r : after) after_z[r.recording + "." + r.observable] = r.z;
  double top = 3;
  for (const auto& r : before) top = std::max(top, std::abs(r.z));
  for (const auto& r : after) top = std::max(top, std::abs(r.z));
  top = std::ceil(top);
  const double row = 26, left = 330, width = 360, mid = left + width / 2;
  const double h = row * static_cast<double>(before.size()) + 50;
  auto x = [&](double z) { return mid + z / top * width / 2; };
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' id='plot-residuals' width='" << left + width + 20
    << "' height='" << h << "' font-family='sans-serif' font-size='12'>";
  for (double z : {-2.0, 2.0})
    s << "<line x1='" << x(z) << "' y1='10' x2='" << x(z) << "' y2='" << h - 30
      << "' stroke='#999' stroke-dasharray='4 3'/>";
  s << "<line x1='" << mid << "' y1='10' x2='" << mid << "' y2='" << h - 30 << "' stroke='#000'/>";
  for (size_t i = 0; i < before.size(); ++i) {
    const auto& r = before[i];
    const double y = 14 + row * static_cast<double>(i);
    s << "<text x='" << left - 6 << "' y='" << y + 12 << "' text-anchor='end'>"
      << htmlEscape(r.recording + "." + r.observable) << "</text>";
    auto bar = [&](double z, double dy, const char* colour) {
      s << "<rect x='" << std::min(x(z), mid) << "' y='" << y + dy << "' width='"
        << std::abs(x(z) - mid) << "' height='9' fill='" << colour << "'/>";
    };
    bar(r.z, 0, "#999999");
    const auto it = after_z.find(r.recording + "." + r.observable);
    if (it != after_z.end()) bar(it->second, 10, "#1f77b4");
  }
  s << "<text x='" << x(-top) << "' y='" << h - 14 << "'>" << -top << "</text><text x='" << mid
    << "' y='" << h - 14 << "' text-anchor='middle'>0</text><text x='" << x(top) << "' y='"
    << h - 14 << "' text-anchor='end'>" << top << "</text><text x='" << mid << "' y='" << h - 2
    << "' text-anchor='middle'>normalised residual z (sigma): grey before, blue after; dashed "
       "+-2</text></svg>";
  return s.str();
}

// The gap after each stage (the baseline, then each round's winner).
std::string gapPlot(const DiagnosisResult& r) {
  compare::SvgSeries g{"gap (sum z^2)", {0}, {r.gap_before}, "#1f77b4", false};
  for (const auto& round : r.rounds)
    if (round.winner >= 0) {
      g.x.push_back(round.index);
      g.y.push_back(round.candidates[static_cast<size_t>(round.winner)].twin.gap);
    }
  compare::SvgSeries n{"expected from noise (the residuals' count)",
                       {0, std::max(1.0, g.x.back())},
                       {static_cast<double>(r.final_twins.residuals.size()),
                        static_cast<double>(r.final_twins.residuals.size())},
                       "#999999",
                       true};
  compare::SvgPlot p;
  p.id = "plot-gap";
  p.title = "The gap, before and after each added effect";
  p.x_label = "round (0: the model's own calibration)";
  p.y_label = "sum of z^2";
  p.width = 480;
  p.height = 300;
  p.series = {g, n};
  return compare::renderSvg(p);
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  if (in) s << in.rdbuf();
  return s.str();
}

// The first plot of a twin's report (the profile overlay of a slump, the force-time overlay of
// a hopper), its id replaced; "" when the report is missing.
std::string overlayOf(const std::string& report, const std::string& id) {
  const std::string text = readText(report);
  const size_t a = text.find("<svg");
  const size_t b = a == std::string::npos ? a : text.find("</svg>", a);
  if (b == std::string::npos) return "";
  std::string svg = text.substr(a, b + 6 - a);
  const size_t id_at = svg.find("id='");
  if (id_at != std::string::npos && id_at < svg.find('>'))
    svg.replace(id_at + 4, svg.find('\'', id_at + 4) - id_at - 4, id);
  return svg;
}

std::string recordingTable(const std::vector<Residual>& before,
                           const std::vector<Residual>& after) {
  std::map<std::string, const Residual*> a;
  for (const auto& r : after) a[r.recording + "." + r.observable] = &r;
  std::ostringstream s;
  s << "<table id='before-after'><tr><th>recording</th><th>observable</th><th>recorded</th>"
       "<th>sigma</th><th>before</th><th>z before</th><th>after</th><th>z after</th></tr>";
  for (const auto& r : before) {
    const auto it = a.find(r.recording + "." + r.observable);
    s << "<tr><td>" << htmlEscape(r.recording) << "</td><td>" << htmlEscape(r.observable)
      << "</td><td>" << number(r.experiment) << " " << htmlEscape(r.unit) << "</td><td>"
      << number(r.sigma, 3) << "</td><td>" << number(r.simulation) << "</td><td>" << number(r.z, 3)
      << "</td>";
    if (it != a.end())
      s << "<td>" << number(it->second->simulation) << "</td><td>" << number(it->second->z, 3)
        << "</td>";
    else
      s << "<td>-</td><td>-</td>";
    s << "</tr>";
  }
  s << "</table>";
  return s.str();
}

std::string candidateTable(const Round& round) {
  std::ostringstream s;
  s << "<table id='candidates-" << round.index
    << "'><tr><th>effect</th><th>signature explained "
       "/ contradicted (sigma)</th><th>added parameters</th><th>strength (95 % interval)</th>"
       "<th>gap</th><th>criterion (AIC)</th><th>outcome</th></tr>";
  for (size_t k = 0; k < round.candidates.size(); ++k) {
    const auto& c = round.candidates[k];
    s << "<tr><td>" << htmlEscape(c.candidate.effect->name) << "</td><td>"
      << number(c.candidate.match.explained, 3) << " / "
      << number(c.candidate.match.contradicted, 3) << "</td><td>"
      << c.candidate.change.parameters.size() << "</td>";
    if (c.calibrated) {
      s << "<td>"
        << (c.strength_key.empty()
                ? std::string("-")
                : htmlEscape(c.strength_key) + " = " + number(c.strength) + " [" +
                      number(c.strength_lo) + ", " + number(c.strength_hi) + "]")
        << "</td><td>" << number(c.twin.gap, 3) << "</td><td>" << number(c.criterion, 3)
        << "</td><td>"
        << (static_cast<int>(k) == round.winner ? "<b>named</b>"
            : std::count(round.not_separable.begin(), round.not_separable.end(),
                         static_cast<int>(k))
                ? "not separable from the named one"
                : "calibrated")
        << "</td>";
    } else {
      s << "<td>-</td><td>-</td><td>-</td><td>" << htmlEscape(c.skipped) << "</td>";
    }
    s << "</tr>";
  }
  s << "</table>";
  return s.str();
}

std::string roundSection(const Round& round) {
  std::ostringstream s;
  s << "<h2>Round " << round.index << "</h2><p>Start: " << htmlEscape(round.start_material)
    << "</p><p id='adequacy-" << round.index << "'>Adequacy: " << htmlEscape(round.adequacy.text)
    << "</p>";
  if (round.adequacy.adequate) return s.str();
  s << "<p>Where it disagrees: " << htmlEscape(round.signature.text) << "</p>"
    << candidateTable(round) << "<p><b>" << htmlEscape(round.verdict) << "</b></p>";
  return s.str();
}

std::string overlays(const DiagnosisResult& r, const std::string& dir) {
  if (r.rounds.empty()) return "";
  const TwinSet& before = r.rounds.front().before;
  std::ostringstream s;
  for (size_t k = 0; k < before.reports.size(); ++k) {
    const std::string name = fs::path(before.reports[k]).parent_path().filename().string();
    s << "<h3>" << htmlEscape(name) << "</h3><div class='pair'><div><p>Before (<a href='"
      << htmlEscape(before.reports[k]) << "'>twin</a>)</p>"
      << overlayOf((fs::path(dir) / before.reports[k]).string(),
                   "overlay-" + std::to_string(k) + "-before")
      << "</div>";
    if (k < r.final_twins.reports.size())
      s << "<div><p>After (<a href='" << htmlEscape(r.final_twins.reports[k]) << "'>twin</a>)</p>"
        << overlayOf((fs::path(dir) / r.final_twins.reports[k]).string(),
                     "overlay-" + std::to_string(k) + "-after")
        << "</div>";
    s << "</div>";
  }
  return s.str();
}

}  // namespace

std::string diagnosisReportHtml(const DiagnosisSpec& spec, const DiagnosisResult& r,
                                const std::string& dir) {
  std::ostringstream s;
  s << "<!DOCTYPE html><html><head><meta charset='utf-8'><title>graintwin diagnosis</title>"
       "<style>body{font-family:sans-serif;max-width:1600px;margin:1em auto}table{border-"
       "collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;text-align:"
       "left}.pair{display:flex;gap:1em;flex-wrap:wrap}</style></head><body>"
    << "<h1>Diagnosis of " << htmlEscape(spec.model.material) << "</h1><p>Recordings:";
  for (const auto& rec : spec.model.recordings) s << " " << htmlEscape(rec);
  s << "</p><p id='verdict'><b>Verdict: " << htmlEscape(r.verdict) << ".</b> "
    << htmlEscape(r.verdict_text) << "</p>";
  s << "<table id='gap'><tr><th></th><th>gap (sum z^2)</th><th>residuals</th></tr><tr><td>before "
       "(the model calibrated)</td><td>"
    << number(r.gap_before, 4) << "</td><td>"
    << (r.rounds.empty() ? 0 : r.rounds.front().before.residuals.size())
    << "</td></tr><tr><td>after (" << htmlEscape(r.final_material) << ")</td><td>"
    << number(r.gap_after, 4) << "</td><td>" << r.final_twins.residuals.size()
    << "</td></tr><tr><td>shrink</td><td>" << number(100 * gapShrink(r), 3)
    << " %</td><td></td></tr></table>";
  s << "<p>" << r.simulations << " simulations in the campaigns (budget " << spec.budget << "), "
    << r.twin_simulations << " twins, " << number(r.wall_time, 4)
    << " s of simulation wall clock in all.</p>";
  if (!r.rounds.empty()) {
    s << "<h2>Residuals before and after</h2>"
      << residualPlot(r.rounds.front().before.residuals, r.final_twins.residuals)
      << recordingTable(r.rounds.front().before.residuals, r.final_twins.residuals) << gapPlot(r);
    s << "<h2>Overlays, before and after</h2>" << overlays(r, dir);
  }
  for (const auto& round : r.rounds) s << roundSection(round);
  s << "</body></html>\n";
  return s.str();
}

}  // namespace graintwin::diagnose
