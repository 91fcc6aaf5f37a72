#include "graintwin/compare/report_html.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "graintwin/compare/html_text.h"
#include "graintwin/compare/svg_plot.h"
#include "graintwin/core/atomic_file.h"
#include "graintwin/core/error.h"
#include "report_sections.h"

namespace graintwin::compare {
namespace {

const char* kStyle = R"(
body { font-family: sans-serif; margin: 2em; color: #222; max-width: 1400px; }
h1 { font-size: 1.5em; } h2 { font-size: 1.2em; margin-top: 2em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 0.5em 0; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.pass { background: #dff0d8; } .fail { background: #f2dede; } .not-judged { background: #f5f5f5; }
.summary { font-size: 1.1em; padding: 0.5em; border: 1px solid #ccc; display: inline-block; }
.pair { display: inline-block; margin: 0 1em 1em 0; vertical-align: top; }
.pair img { max-width: 420px; border: 1px solid #999; display: block; }
tr.chosen { font-weight: bold; }
.warnings li { color: #8a6d3b; } code { font-size: 0.9em; word-break: break-all; }
)";

// The family-wise verdict in words: what it means for a recording with several metrics.
std::string familySentence(const FamilyVerdict& f) {
  std::ostringstream s;
  s << "<p id='family-verdict'>Over all " << f.judged << " judged metrics at once (family-wise "
    << f.level * 100 << " %: each at " << std::setprecision(4) << f.per_metric_level * 100
    << " %, Sidak): ";
  auto keys = [](const std::vector<std::string>& list) {
    std::string t;
    for (const auto& k : list) t += (t.empty() ? "" : ", ") + htmlEscape(k);
    return t;
  };
  if (!f.passed)
    s << "<b>inconsistent</b>; beyond the family-wise bound: " << keys(f.outside) << ".";
  else
    s << "<b>consistent</b> with the recording.";
  if (!f.within_family_only.empty())
    s << " Out at 95 % on its own but within the family-wise bound (one of " << f.judged
      << " metrics is out that often by chance): " << keys(f.within_family_only) << ".";
  s << "</p>\n";
  return s.str();
}

std::string summary(const Comparison& c) {
  const bool all_pass = c.count(Verdict::fail) == 0;
  std::ostringstream s;
  s << "<p class='summary " << (c.passed() ? "pass" : "fail") << "' id='verdict'>"
    << (all_pass ? "All judged metrics within tolerance" : "Some metrics out of tolerance");
  if (c.replicates > 1)
    s << (all_pass ? " or the simulation's scatter" : " and beyond the simulation's scatter")
      << " (" << c.replicates << " replicates)";
  s << ": " << c.count(Verdict::pass) << " pass, " << c.count(Verdict::fail) << " fail, "
    << c.count(Verdict::not_judged) << " not judged.</p>\n";
  if (c.family) s << familySentence(*c.family);
  return s.str();
}

}  // namespace

std::string reportHtml(const Comparison& c) {
  std::string h = "<!DOCTYPE html>\n<html lang='en'>\n<head>\n<meta charset='utf-8'>\n<title>" +
                  htmlEscape(c.title) + "</title>\n<style>" + kStyle +
                  "</style>\n</head>\n<body>\n";
  h += "<h1>" + htmlEscape(c.title) + "</h1>\n";
  h += "<p>graintwin " + htmlEscape(GRAINTWIN_VERSION) + ", compared " + htmlEscape(c.created_utc) +
       ". Differences are simulation minus experiment.</p>\n";
  h += summary(c);
  h += detail::metricsSection("Metrics", "metrics", c.metrics);
  h += detail::plotsSection(c);
  h += detail::imagesSection(c.images, c.experiment.drum.has_value());
  h += detail::alignmentSection(c);
  if (!c.vision_error.empty())
    h += detail::metricsSection(
        "Vision method error (simulation rendered and measured by vision, minus measured on "
        "the particles)",
        "vision-error", c.vision_error);
  h += detail::tolerancesSection(c.tolerances);
  h += detail::provenanceSection(c);
  h += detail::warningsSection(c.warnings);
  return h + "</body>\n</html>\n";
}

void writeReport(const Comparison& c, const std::string& path) {
  writeFileAtomically(path, reportHtml(c));
}

ReportEntry reportEntry(const Comparison& c, const std::string& href) {
  return {c.title,
          href,
          c.experiment.provenance.source,
          c.count(Verdict::pass),
          c.count(Verdict::fail),
          c.count(Verdict::not_judged)};
}

std::string indexHtml(const std::vector<ReportEntry>& entries, const std::string& title) {
  std::string h = "<!DOCTYPE html>\n<html lang='en'>\n<head>\n<meta charset='utf-8'>\n<title>" +
                  htmlEscape(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  h += "<h1>" + htmlEscape(title) +
       "</h1>\n<table id='reports'>\n<tr><th>report</th>"
       "<th>experiment</th><th>pass</th><th>fail</th><th>not judged</th></tr>\n";
  for (const ReportEntry& e : entries) {
    h += std::string("<tr class='") + (e.failed ? "fail" : "pass") + "'><td><a href='" +
         htmlEscape(e.href) + "'>" + htmlEscape(e.title) + "</a></td><td>" + htmlEscape(e.source) +
         "</td><td class='num'>" + std::to_string(e.passed) + "</td><td class='num'>" +
         std::to_string(e.failed) + "</td><td class='num'>" + std::to_string(e.not_judged) +
         "</td></tr>\n";
  }
  return h + "</table>\n</body>\n</html>\n";
}

void writeIndex(const std::vector<ReportEntry>& entries, const std::string& title,
                const std::string& path) {
  writeFileAtomically(path, indexHtml(entries, title));
}

}  // namespace graintwin::compare
