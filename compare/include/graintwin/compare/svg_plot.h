// A small SVG line-plot writer for the report: axes with "nice" ticks (1, 2, 5 x 10^k), tick
// labels, axis labels, a title, a legend (for two or more series) and polylines (solid or dashed).
// All text escaped.
#pragma once

#include <string>
#include <vector>

namespace graintwin::compare {

struct SvgSeries {
  std::string label;               // legend text
  std::vector<double> x;           // in the plot's x unit
  std::vector<double> y;           // same length as x
  std::string colour = "#1f77b4";  // CSS colour
  bool dashed = false;
};

// A shaded band between two curves (e.g. min-max of simulation replicates), drawn under the
// lines as one polygon per finite run of points.
struct SvgBand {
  std::string label;               // legend text
  std::vector<double> x;           // in the plot's x unit
  std::vector<double> low, high;   // same length as x, in the plot's y unit
  std::string colour = "#d62728";  // CSS colour (drawn at 25 % opacity)
};

struct SvgPlot {
  std::string id;  // element id (for tests and links), e.g. "plot-profile"
  std::string title;
  std::string x_label;  // with its unit, e.g. "x from the pile axis (mm)"
  std::string y_label;
  double width = 640, height = 360;  // px
  bool equal_aspect = false;         // same scale on both axes (profiles)
  std::vector<SvgSeries> series;
  std::vector<SvgBand> bands;  // drawn first, listed in the legend after the series
};

// Ticks covering [lo, hi]: about `target` values at a step of 1, 2 or 5 x 10^k.
std::vector<double> niceTicks(double lo, double hi, int target = 6);

// The <svg> element (throws graintwin::Error when no series has a finite point).
std::string renderSvg(const SvgPlot& plot);

}  // namespace graintwin::compare
