#include "graintwin/compare/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "graintwin/compare/html_text.h"
#include "graintwin/core/error.h"

namespace graintwin::compare {
namespace {

struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
  // A zero-width extent widened so that the axis has a span.
  void widen() {
    if (hi > lo) return;
    const double pad = lo == 0 ? 1.0 : std::abs(lo) * 0.1;
    lo -= pad;
    hi += pad;
  }
};

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// Tick label with as many decimals as the step needs.
std::string tickLabel(double v, double step) {
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  if (std::abs(v) < step * 1e-6) v = 0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

struct Frame {
  double left = 70, right = 20, top = 36, bottom = 52;  // px margins
  double x0, x1, y0, y1;                                // data range of the axes
  double w, h;                                          // px size of the plot area
  double px(double x) const { return left + (x - x0) / (x1 - x0) * w; }
  double py(double y) const { return top + (y1 - y) / (y1 - y0) * h; }
};

std::string axes(const Frame& f, const std::vector<double>& xt, const std::vector<double>& yt,
                 const SvgPlot& p) {
  std::string s;
  s += "<rect class='plot-area' x='" + num(f.left) + "' y='" + num(f.top) + "' width='" + num(f.w) +
       "' height='" + num(f.h) + "' fill='white' stroke='#444'/>\n";
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1, ystep = yt.size() > 1 ? yt[1] - yt[0] : 1;
  for (double x : xt) {
    const double X = f.px(x);
    s += "<line x1='" + num(X) + "' y1='" + num(f.top) + "' x2='" + num(X) + "' y2='" +
         num(f.top + f.h) + "' stroke='#e3e3e3'/>";
    s += "<text class='tick' x='" + num(X) + "' y='" + num(f.top + f.h + 16) +
         "' text-anchor='middle'>" + htmlEscape(tickLabel(x, xstep)) + "</text>\n";
  }
  for (double y : yt) {
    const double Y = f.py(y);
    s += "<line x1='" + num(f.left) + "' y1='" + num(Y) + "' x2='" + num(f.left + f.w) + "' y2='" +
         num(Y) + "' stroke='#e3e3e3'/>";
    s += "<text class='tick' x='" + num(f.left - 6) + "' y='" + num(Y + 4) +
         "' text-anchor='end'>" + htmlEscape(tickLabel(y, ystep)) + "</text>\n";
  }
  s += "<text class='title' x='" + num(f.left + f.w / 2) +
       "' y='20' text-anchor='middle' "
       "font-weight='bold'>" +
       htmlEscape(p.title) + "</text>\n";
  s += "<text class='xlabel' x='" + num(f.left + f.w / 2) + "' y='" + num(p.height - 10) +
       "' text-anchor='middle'>" + htmlEscape(p.x_label) + "</text>\n";
  const double ly = f.top + f.h / 2;
  s += "<text class='ylabel' x='16' y='" + num(ly) +
       "' text-anchor='middle' transform='rotate(-90 16 " + num(ly) + ")'>" +
       htmlEscape(p.y_label) + "</text>\n";
  return s;
}

// One polyline per finite run of points (a NaN breaks the line).
std::string line(const Frame& f, const SvgSeries& s) {
  std::string out, pts;
  const std::string style = "fill='none' stroke='" + htmlEscape(s.colour) + "' stroke-width='1.8'" +
                            (s.dashed ? " stroke-dasharray='6 4'" : "");
  auto flush = [&] {
    if (!pts.empty()) out += "<polyline class='series' " + style + " points='" + pts + "'/>\n";
    pts.clear();
  };
  for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      flush();
      continue;
    }
    pts += num(f.px(s.x[i])) + "," + num(f.py(s.y[i])) + " ";
  }
  flush();
  return out;
}

// One polygon per finite run of points: along `high`, back along `low`.
std::string band(const Frame& f, const SvgBand& b) {
  std::string out, upper, lower;
  auto flush = [&] {
    if (!upper.empty())
      out += "<polygon class='band' fill='" + htmlEscape(b.colour) +
             "' fill-opacity='0.25' stroke='none' points='" + upper + lower + "'/>\n";
    upper.clear();
    lower.clear();
  };
  for (size_t i = 0; i < b.x.size() && i < b.low.size() && i < b.high.size(); ++i) {
    if (!std::isfinite(b.x[i]) || !std::isfinite(b.low[i]) || !std::isfinite(b.high[i])) {
      flush();
      continue;
    }
    upper += num(f.px(b.x[i])) + "," + num(f.py(b.high[i])) + " ";
    lower = num(f.px(b.x[i])) + "," + num(f.py(b.low[i])) + " " + lower;
  }
  flush();
  return out;
}

std::string legend(const Frame& f, const SvgPlot& p) {
  const std::vector<SvgSeries>& series = p.series;
  const size_t entries = series.size() + p.bands.size();
  // Top left, on a white box: the plots here start flat (floor, baseline) on the left.
  std::string s = "<g class='legend'><rect x='" + num(f.left + 6) + "' y='" + num(f.top + 4) +
                  "' width='250' height='" + num(16.0 * static_cast<double>(entries) + 6) +
                  "' fill='white' fill-opacity='0.85' stroke='#bbb'/>";
  double y = f.top + 18;
  for (const SvgSeries& e : series) {
    const double x = f.left + 12;
    s += "<line x1='" + num(x) + "' y1='" + num(y - 4) + "' x2='" + num(x + 24) + "' y2='" +
         num(y - 4) + "' stroke='" + htmlEscape(e.colour) + "' stroke-width='2'" +
         (e.dashed ? " stroke-dasharray='6 4'" : "") + "/>";
    s += "<text x='" + num(x + 30) + "' y='" + num(y) + "'>" + htmlEscape(e.label) + "</text>\n";
    y += 16;
  }
  for (const SvgBand& b : p.bands) {
    const double x = f.left + 12;
    s += "<rect x='" + num(x) + "' y='" + num(y - 10) + "' width='24' height='10' fill='" +
         htmlEscape(b.colour) + "' fill-opacity='0.25'/>";
    s += "<text x='" + num(x + 30) + "' y='" + num(y) + "'>" + htmlEscape(b.label) + "</text>\n";
    y += 16;
  }
  return s + "</g>\n";
}

}  // namespace

std::vector<double> niceTicks(double lo, double hi, int target) {
  if (!(hi > lo) || target < 1) return {lo};
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + step * 1e-9; t += step)
    ticks.push_back(t);
  return ticks;
}

std::string renderSvg(const SvgPlot& p) {
  Extent ex, ey;
  for (const SvgSeries& s : p.series)
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        ex.add(s.x[i]);
        ey.add(s.y[i]);
      }
  for (const SvgBand& b : p.bands)
    for (size_t i = 0; i < b.x.size() && i < b.low.size() && i < b.high.size(); ++i)
      if (std::isfinite(b.x[i]) && std::isfinite(b.low[i]) && std::isfinite(b.high[i])) {
        ex.add(b.x[i]);
        ey.add(b.low[i]);
        ey.add(b.high[i]);
      }
  if (ex.empty()) throw Error("plot '" + p.title + "' has no finite point", GT_CODE_LOCATION);
  ex.widen();
  ey.widen();
  Frame f;
  f.w = p.width - f.left - f.right;
  f.h = p.height - f.top - f.bottom;
  std::vector<double> xt = niceTicks(ex.lo, ex.hi), yt = niceTicks(ey.lo, ey.hi);
  // Axes end on ticks outside the data.
  const double xs = xt.size() > 1 ? xt[1] - xt[0] : 1, ys = yt.size() > 1 ? yt[1] - yt[0] : 1;
  f.x0 = std::floor(ex.lo / xs + 1e-9) * xs;
  f.x1 = std::ceil(ex.hi / xs - 1e-9) * xs;
  f.y0 = std::floor(ey.lo / ys + 1e-9) * ys;
  f.y1 = std::ceil(ey.hi / ys - 1e-9) * ys;
  SvgPlot sized = p;     // equal aspect may make the plot lower than asked
  if (p.equal_aspect) {  // one data unit as long on both axes
    const double sx = (f.x1 - f.x0) / f.w, sy = (f.y1 - f.y0) / f.h;
    if (sx > sy) {  // flat data: a lower plot (at least 120 px of plot area), then a taller y span
      f.h = std::max(120.0, (f.y1 - f.y0) / sx);
      sized.height = f.h + f.top + f.bottom;
      f.y1 = f.y0 + sx * f.h;
    } else {
      f.x1 = f.x0 + sy * f.w;
    }
  }
  xt = niceTicks(f.x0, f.x1);
  yt = niceTicks(f.y0, f.y1);
  std::string s = "<svg xmlns='http://www.w3.org/2000/svg' class='plot' id='" + htmlEscape(p.id) +
                  "' width='" + num(p.width) + "' height='" + num(sized.height) +
                  "' viewBox='0 0 " + num(p.width) + " " + num(sized.height) +
                  "' font-family='sans-serif' font-size='12'>\n";
  s += axes(f, xt, yt, sized);
  for (const SvgBand& b : p.bands) s += band(f, b);
  for (const SvgSeries& e : p.series) s += line(f, e);
  if (p.series.size() + p.bands.size() > 1) s += legend(f, p);  // one line: the y label says it
  return s + "</svg>\n";
}

}  // namespace graintwin::compare
