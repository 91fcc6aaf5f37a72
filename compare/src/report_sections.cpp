#include "report_sections.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "graintwin/compare/html_text.h"
#include "graintwin/core/error.h"

namespace graintwin::compare::detail {
namespace {

constexpr double kGravity = 9.80665;  // m/s^2, standard gravity (the alignment's default)

std::string cell(const std::string& text, const char* cls = nullptr) {
  return std::string("<td") + (cls ? std::string(" class='") + cls + "'" : "") + ">" +
         htmlEscape(text) + "</td>";
}

std::string verdictClass(Verdict v) {
  return v == Verdict::pass ? "pass" : v == Verdict::fail ? "fail" : "not-judged";
}

std::string rows(const std::vector<std::pair<std::string, std::string>>& kv) {
  std::string h;
  for (const auto& [k, v] : kv)
    h += "<tr>" + cell(k) + "<td><code>" + htmlEscape(v) + "</code></td></tr>\n";
  return h;
}

std::string shiftRow(const ShiftEstimate& s, const std::string& chosen) {
  return "<tr" + std::string(s.method == chosen ? " class='chosen'" : "") + ">" + cell(s.method) +
         cell(s.valid ? "yes" : "no") + cell(number(s.shift), "num") +
         cell(number(s.uncertainty), "num") + cell(number(s.conditioning), "num") + cell(s.note) +
         "</tr>\n";
}

std::string anchorRow(const std::string& side, const PlatformAnchors& a) {
  return "<tr>" + cell(side) + cell(a.arrival_found ? number(a.arrival_time) : "-", "num") +
         cell(number(a.noise_sigma), "num") + cell(number(a.onset_snr), "num") +
         cell(a.steady_found ? number(a.step_height) : "-", "num") +
         cell(a.steady_found ? number(a.steady_slope) : "-", "num") +
         cell(a.steady_found ? number(a.zero_crossing_time) : "-", "num") +
         cell(a.steady_found ? number(a.implied_fall_time) : "-", "num") +
         cell(number(a.final_force), "num") + "</tr>\n";
}

// The free-fall time sqrt(2 h / g) of each side's drop height, next to the implied ones.
std::string fallTimeNote(const Comparison& c) {
  std::string parts;
  for (const Observables* o : {&c.experiment, &c.simulation}) {
    if (!o->hopper || !o->hopper->drop_height) continue;
    const double h = *o->hopper->drop_height;
    parts += (parts.empty() ? "" : "; ") + o->label + ": h = " + number(h * 1e3) +
             " mm, t_f = " + number(std::sqrt(2 * h / kGravity)) + " s";
  }
  return parts.empty()
             ? ""
             : "<p>Free fall from the drop height, sqrt(2 h / g): " + htmlEscape(parts) + ".</p>\n";
}

}  // namespace

std::string number(double v) {
  if (!std::isfinite(v)) return std::isinf(v) ? (v > 0 ? "inf" : "-inf") : "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

namespace {

// "value unit" of a scaled SI value, "-" when absent.
std::string withUnit(const std::optional<double>& v, double scale, const std::string& unit) {
  return v ? number(*v * scale) + (unit.empty() ? "" : " " + unit) : "-";
}

// The replicates' columns of one metric: spread (N), combined uncertainty, |d| / u_c.
std::string spreadCells(const Metric& m, const std::string& unit) {
  if (!m.replicates) return cell("-", "num") + cell("-", "num") + cell("-", "num");
  const ReplicateSpread& s = m.replicates->spread;
  return cell(number(s.spread * m.scale) + unit + " (N = " + std::to_string(s.replicates) + ")",
              "num") +
         cell(number(s.combined_uncertainty * m.scale) + unit +
                  " (k = " + number(s.coverage_factor) + ")",
              "num") +
         cell(number(std::abs(s.normalised_residual)), "num");
}

}  // namespace

std::string metricsSection(const std::string& title, const std::string& id,
                           const std::vector<Metric>& metrics) {
  std::string h = "<h2>" + htmlEscape(title) + "</h2>\n";
  if (metrics.empty()) return h + "<p>No quantity measured on both sides.</p>\n";
  bool spread = false;
  for (const Metric& m : metrics) spread |= m.replicates.has_value();
  h += "<table id='" + htmlEscape(id) +
       "'>\n<tr><th>metric</th><th>value d</th><th>&plusmn; u (measurement)</th>" +
       std::string(spread ? "<th>simulation spread s</th><th>combined u<sub>c</sub></th>"
                            "<th>|d| / u<sub>c</sub></th>"
                          : "") +
       "<th>tolerance</th><th>judged against</th><th>verdict</th><th>experiment</th>"
       "<th>simulation</th><th>definition</th></tr>\n";
  for (const Metric& m : metrics) {
    const std::string unit = m.unit.empty() ? "" : " " + m.unit;
    const std::optional<double> threshold = verdictThreshold(m);
    h += "<tr class='" + verdictClass(m.verdict) + "'>" + cell(m.label + " [" + m.key + "]") +
         cell(number(m.value * m.scale) + unit, "num") +
         cell(withUnit(m.uncertainty, m.scale, m.unit), "num") +
         (spread ? spreadCells(m, unit) : "") +
         cell(m.tolerance ? "\u2264 " + withUnit(m.tolerance, m.scale, m.unit) : "-", "num") +
         cell(threshold ? "\u2264 " + withUnit(threshold, m.scale, m.unit) : "-", "num") +
         cell(verdictName(m.verdict)) +
         cell(withUnit(m.experiment, m.quantity_scale, m.quantity_unit), "num") +
         cell(withUnit(m.simulation, m.quantity_scale, m.quantity_unit), "num") + cell(m.note) +
         "</tr>\n";
  }
  h += "</table>\n";
  if (spread)
    h += "<p>With simulation replicates the difference d is the recording against the "
         "replicates' mean; s is their sample standard deviation; u<sub>c</sub> = "
         "sqrt(u<sup>2</sup> + s<sup>2</sup> (1 + 1/N)); a metric passes when |d| is at most "
         "the larger of the tolerance and k u<sub>c</sub> (k: Student's t at 97.5 % for the "
         "Welch-Satterthwaite degrees of freedom).</p>\n";
  return h;
}

std::string drumImagesSection(const std::vector<ImagePair>& pairs) {
  std::string h = "<h2>Time-averaged images</h2>\n<div id='images'>\n";
  for (const ImagePair& p : pairs) {
    h += "<div class='pair-row'>\n";
    for (const auto* f : {&p.experiment, &p.simulation})
      h += "<figure class='pair'><img alt='" + htmlEscape(f->caption) + "' src='" + pngDataUri(*f) +
           "'><figcaption>" + htmlEscape(f->caption) + "</figcaption></figure>\n";
    h += "</div>\n";
  }
  return h + "</div>\n";
}

std::string imagesSection(const std::vector<ImagePair>& pairs, bool drum) {
  if (pairs.empty()) return "";  // no images on one side or both: the warnings say which
  if (drum) return drumImagesSection(pairs);
  std::string h = "<h2>Images at matching times after the release</h2>\n";
  h += "<div id='images'>\n";
  for (const ImagePair& p : pairs) {
    h += "<div class='pair-row'><p>t = " + number(p.time) +
         " s after the release (frame mismatch " + number(p.mismatch) + " s)</p>\n";
    for (const auto* f : {&p.experiment, &p.simulation}) {
      const char* side = f == &p.experiment ? "experiment" : "simulation (rendered)";
      h += "<figure class='pair'><img alt='" +
           htmlEscape(std::string(side) + " at " + number(f->time) + " s") + "' src='" +
           pngDataUri(*f) + "'><figcaption>" + htmlEscape(side) + ", t = " + number(f->time) +
           " s" + (f->caption.empty() ? "" : ": " + htmlEscape(f->caption)) +
           "</figcaption></figure>\n";
    }
    h += "</div>\n";
  }
  return h + "</div>\n";
}

std::string alignmentSection(const Comparison& c) {
  std::string h = "<h2>Alignment</h2>\n";
  for (const auto& [what, p] :
       {std::pair{"pile", &c.pile}, std::pair{"pile below the hopper", &c.pile_below}})
    if (*p)
      h += "<p>Profiles of the " + std::string(what) +
           " aligned on their pile axes (silhouette centre of mass): experiment axis at " +
           number((*p)->experiment_axis * 1e3) + " mm, simulation axis at " +
           number((*p)->simulation_axis * 1e3) + " mm in their own frames; " +
           std::to_string((*p)->x.size()) + " points of common support.</p>\n";
  if (!c.force) return h;
  const ForceAlignment& a = *c.force;
  h += "<p>Force-time: shift " + number(a.shift) + " s &plusmn; " + number(a.shift_uncertainty) +
       " s (t_experiment = t_simulation + shift) from <b>" +
       htmlEscape(a.chosen.empty() ? "no valid estimate" : a.chosen) +
       "</b>, the valid estimate with the smaller uncertainty.</p>\n";
  h += "<table id='alignment'>\n<tr><th>method</th><th>valid</th><th>shift (s)</th><th>u (s)</th>"
       "<th>conditioning</th><th>note</th></tr>\n" +
       shiftRow(a.onset, a.chosen) + shiftRow(a.cross_correlation, a.chosen) +
       shiftRow(a.anchor, a.chosen) + "</table>\n";
  h += "<p>Conditioning: onset, the smaller step-height-to-noise ratio of the two signals; "
       "cross-correlation, the peak-to-sidelobe ratio of the dF/dt correlation.</p>\n";
  h += "<table id='anchors'>\n<tr><th>platform anchors</th><th>arrival (s)</th><th>noise (N)</th>"
       "<th>onset SNR</th><th>step W g t_f (N)</th><th>slope W g (N/s)</th>"
       "<th>steady line at baseline (s)</th><th>implied t_f (s)</th><th>final (N)</th></tr>\n" +
       anchorRow(c.experiment.label, a.experiment) + anchorRow(c.simulation.label, a.simulation) +
       "</table>\n";
  return h + fallTimeNote(c);
}

std::string tolerancesSection(const Tolerances& t) {
  std::string h = "<h2>Tolerances</h2>\n<table id='tolerances'>\n";
  for (const auto& [key, value] : toleranceValues(t))
    h += "<tr>" + cell(key) + cell(number(value), "num") + "</tr>\n";
  return h + "</table>\n";
}

std::string provenanceSection(const Comparison& c) {
  std::string h = "<h2>Parameters, versions and inputs</h2>\n";
  std::vector<const Observables*> sides{&c.experiment, &c.simulation};
  if (c.simulation_rendered) sides.push_back(&*c.simulation_rendered);
  for (const Observables* o : sides) {
    const Provenance& p = o->provenance;
    h += "<h3>" + htmlEscape(o->label) + "</h3>\n<table class='provenance'>\n" +
         rows({{"source", p.source}, {"kind", p.kind}, {"version", p.version}});
    if (!p.segmentation.empty())
      h += rows({{"segmentation", p.segmentation + " (" + p.segmentation_reason + ")"}});
    for (const auto& [k, v] : p.parameters) h += rows({{"parameter " + k, v}});
    for (const auto& [k, v] : p.hashes) h += rows({{"sha256 " + k, v}});
    h += "</table>\n";
  }
  return h;
}

std::string warningsSection(const std::vector<std::string>& warnings) {
  if (warnings.empty()) return "";
  std::string h = "<h2>Warnings</h2>\n<ul class='warnings'>\n";
  for (const std::string& w : warnings) h += "<li>" + htmlEscape(w) + "</li>\n";
  return h + "</ul>\n";
}

std::string pngDataUri(const ImageFrame& f) {
  std::string bytes = f.png;
  if (bytes.empty()) {
    std::ifstream in(f.path, std::ios::binary);
    GT_REQUIRE_INPUT(in, (InputLocation{f.path, 0, 0, ""}), "cannot read the image");
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  static constexpr char kSignature[] = "\x89PNG\r\n\x1a\n";
  GT_REQUIRE_INPUT(bytes.compare(0, 8, kSignature, 8) == 0,
                   (InputLocation{f.path.empty() ? "image bytes" : f.path, 0, 0, ""}),
                   "not a PNG (no PNG signature)");
  return "data:image/png;base64," + base64Encode(bytes);
}

}  // namespace graintwin::compare::detail
