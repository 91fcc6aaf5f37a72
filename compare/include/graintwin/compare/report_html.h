// The self-contained HTML report of one comparison (no network, no scripts from outside: inline
// SVG plots, PNGs as base64 data URIs, inline CSS) and an index page over several reports.
#pragma once

#include <string>
#include <vector>

#include "graintwin/compare/comparison.h"

namespace graintwin::compare {

// The report: title and verdict summary, metrics table with pass/fail, profile overlay(s),
// force-time overlay, image pairs, alignment details, vision-method error, parameters,
// versions and input hashes of both sides, warnings. Images given by path are read now; an
// unreadable image is an InputError naming the file.
std::string reportHtml(const Comparison& comparison);
void writeReport(const Comparison& comparison, const std::string& path);

// One line of the index page.
struct ReportEntry {
  std::string title;   // the comparison's title
  std::string href;    // link to the report, relative to the index (e.g. "run1/report.html")
  std::string source;  // experiment source
  size_t passed = 0, failed = 0, not_judged = 0;
};
ReportEntry reportEntry(const Comparison& comparison, const std::string& href);

std::string indexHtml(const std::vector<ReportEntry>& entries, const std::string& title);
void writeIndex(const std::vector<ReportEntry>& entries, const std::string& title,
                const std::string& path);

}  // namespace graintwin::compare
