#include "graintwin/vision/base_detection.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "graintwin/core/error.h"
#include "graintwin/core/units.h"

namespace graintwin::vision {
namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

// The region's outline row by row, seen from one side: s(v) is how far out the material reaches
// in row v (the left side as -column, the right side as +column, so a flank has s growing
// downwards on both sides). NaN where a row has no material.
struct SideOutline {
  int top = 0;            // px, row of s[0]
  std::vector<double> s;  // px, per row
  double edge = 0;        // px, s of the region of interest's side (the frame)
  double at(int v) const { return s[v - top]; }
  int last() const { return top + static_cast<int>(s.size()) - 1; }
};

std::pair<SideOutline, SideOutline> outlines(const Segmentation& seg, const cv::Rect& roi) {
  int v0 = std::numeric_limits<int>::max(), v1 = std::numeric_limits<int>::min();
  for (const auto& c : seg.regions)
    for (const cv::Point& p : c) v0 = std::min(v0, p.y), v1 = std::max(v1, p.y);
  SideOutline left, right;
  left.top = right.top = v0;
  left.s.assign(v1 - v0 + 1, kNone);
  right.s.assign(v1 - v0 + 1, kNone);
  for (const auto& c : seg.regions)
    for (const cv::Point& p : c) {
      double& l = left.s[p.y - v0];
      double& r = right.s[p.y - v0];
      l = std::isnan(l) ? -p.x : std::max(l, -double(p.x));
      r = std::isnan(r) ? p.x : std::max(r, double(p.x));
    }
  left.edge = -roi.x;
  right.edge = roi.x + roi.width - 1;
  return {left, right};
}

// s = a + k v on one side (v the image row).
struct SideLine {
  double a = 0, k = 0;  // px, px per row
  double at(double v) const { return a + k * v; }
};

// The flank on one side: the line and the rows of its longest run of points near it.
struct Flank {
  SideLine line;
  int first = 0, last = -1;  // px, rows of the run
  int inliers = 0;           // rows of the run within the tolerance of the line
};

// The longest run of rows within `tol` of `line`, gaps of at most `gap` rows allowed.
Flank longestRun(const SideOutline& o, const SideLine& line, double tol, int gap) {
  Flank best, run;
  run.line = best.line = line;
  for (int v = o.top; v <= o.last(); ++v) {
    const double s = o.at(v);
    if (std::isnan(s) || std::abs(s - line.at(v)) > tol) continue;
    if (run.inliers == 0 || v - run.last > gap) run.first = v, run.inliers = 0;
    run.last = v;
    if (++run.inliers > best.inliers) best = run;
  }
  return best;
}

// Least-squares line through the points of rows [first, last] within `tol` of `line`.
SideLine refit(const SideOutline& o, const SideLine& line, int first, int last, double tol) {
  double n = 0, sv = 0, ss = 0, svv = 0, svs = 0;
  for (int v = first; v <= last; ++v) {
    const double s = o.at(v);
    if (std::isnan(s) || std::abs(s - line.at(v)) > tol) continue;
    n += 1, sv += v, ss += s, svv += double(v) * v, svs += v * s;
  }
  const double det = n * svv - sv * sv;
  if (n < 3 || det <= 0) return line;
  const double k = (n * svs - sv * ss) / det;
  return {(ss - k * sv) / n, k};
}

// Flank slopes believed: 12 to 80 deg from the horizontal (s grows by cot(angle) per row).
constexpr double kMinSlope = 0.176, kMaxSlope = 4.7;

// The sloping straight part of the outline with the most rows: lines through pairs of rows
// (a fixed pattern, so the result is reproducible), the best run refined twice.
Flank findFlank(const SideOutline& o, double tol, int gap) {
  const int n = static_cast<int>(o.s.size());
  Flank best;
  const int step = std::max(1, n / 60);
  for (int i = 0; i < n; i += step)
    for (const double frac : {0.1, 0.2, 0.35}) {
      const int j = i + std::max(3, static_cast<int>(frac * n));
      if (j >= n || std::isnan(o.s[i]) || std::isnan(o.s[j])) continue;
      const double k = (o.s[j] - o.s[i]) / (j - i);
      if (k < kMinSlope || k > kMaxSlope) continue;
      const SideLine line{o.s[i] - k * (o.top + i), k};
      const Flank f = longestRun(o, line, tol, gap);
      if (f.inliers > best.inliers) best = f;
    }
  for (int pass = 0; pass < 2 && best.inliers > 0; ++pass) {
    const SideLine line = refit(o, best.line, best.first, best.last, tol);
    if (line.k < kMinSlope || line.k > kMaxSlope) break;
    best = longestRun(o, line, tol, gap);
  }
  return best;
}

enum class Foot { toes, plate, pipe };

// What the outline does below the flank's run: reach out at once (a plate), turn vertical and
// go on down (a pipe's side), or end / curve in within a few rows (the pile's own foot).
struct SideFoot {
  Foot foot = Foot::toes;
  SideLine wall;  // pipe: the side of the pipe below the flank
};

SideLine wallLine(const SideOutline& o, int first, int last) {
  SideLine flat{0, 0};
  double sum = 0;
  int n = 0;
  for (int v = first; v <= last; ++v)
    if (!std::isnan(o.at(v))) sum += o.at(v), ++n;
  flat.a = n ? sum / n : 0;
  return refit(o, refit(o, flat, first, last, 4.0), first, last, 1.5);
}

SideFoot footOf(const SideOutline& o, const Flank& f, double tol, int reach) {
  int n = 0, out = 0, in = 0;
  const int end = std::min(o.last(), f.last + reach);
  for (int v = f.last + 1; v <= end; ++v) {
    const double s = o.at(v);
    if (std::isnan(s)) continue;
    ++n;
    const double d = s - f.line.at(v);
    out += d > tol;
    in += d < -tol;
  }
  SideFoot r;
  if (n < 3) return r;
  if (out >= 0.6 * n) {
    r.foot = Foot::plate;
    return r;
  }
  if (in < 0.6 * n || o.last() - f.last < reach) return r;
  r.wall = wallLine(o, f.last + 2, std::min(o.last(), f.last + 2 * reach));
  if (std::abs(r.wall.k) < 0.15) r.foot = Foot::pipe;
  return r;
}

// Image point (u, v) of row v on a side's outline coordinate s.
cv::Point2d sidePoint(bool left, double s, double v) {
  return {left ? -s : s, v};
}

// Row where the flank line meets the base line v = p + q u.
double meetRow(bool left, const SideLine& flank, double p, double q) {
  return left ? (p - q * flank.a) / (1 + q * flank.k) : (p + q * flank.a) / (1 - q * flank.k);
}

struct LineFit2 {
  double p = 0, q = 0, rms = 0;  // v = p + q u (px, -, px)
  int points = 0;
};

// v = p + q u through the points, once more without those beyond 2 rms (at least 1 px).
LineFit2 fitRows(const std::vector<cv::Point2d>& pts) {
  LineFit2 best;
  double limit = std::numeric_limits<double>::infinity();
  for (int pass = 0; pass < 2; ++pass) {
    double n = 0, su = 0, sv = 0, suu = 0, suv = 0;
    for (const auto& pt : pts) {
      if (pass > 0 && std::abs(pt.y - (best.p + best.q * pt.x)) > limit) continue;
      n += 1, su += pt.x, sv += pt.y, suu += pt.x * pt.x, suv += pt.x * pt.y;
    }
    const double det = n * suu - su * su;
    if (n < 2 || det <= 0) return best;
    LineFit2 f;
    f.q = (n * suv - su * sv) / det;
    f.p = (sv - f.q * su) / n;
    double e = 0;
    for (const auto& pt : pts) {
      const double r = pt.y - (f.p + f.q * pt.x);
      if (pass == 0 || std::abs(pt.y - (best.p + best.q * pt.x)) <= limit) e += r * r;
    }
    f.points = static_cast<int>(n);
    f.rms = std::sqrt(e / n);
    best = f;
    limit = std::max(1.0, 2 * f.rms);
  }
  return best;
}

std::string degText(double rad) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f deg", rad / units::deg);
  return buf;
}

void lowerConfidence(BaseEstimate& b, double to, const std::string& why) {
  if (to >= b.confidence) return;
  b.confidence = to;
  b.doubt = why;
}

struct Sides {
  SideOutline o[2];  // left, right
  Flank flank[2];
  SideFoot foot[2];
  double tol = 2;
  int reach = 5;
};

// A plate (or board) segmented with the pile: its top edge beside the pile, fitted as one line
// over both sides (long, so a camera roll is measured); the toes are where the flanks meet it.
BaseEstimate plateBase(const Sides& d, const std::vector<EdgePoint>& top) {
  BaseEstimate b;
  b.method = BaseMethod::width_jump;
  b.confidence = 1;
  std::vector<cv::Point2d> pts;
  for (int side = 0; side < 2; ++side) {
    if (d.foot[side].foot != Foot::plate) continue;
    const Flank& f = d.flank[side];
    const double foot_s = f.line.at(f.last) + d.tol;
    for (const EdgePoint& p : top) {
      const double s = side == 0 ? -p.u : p.u;
      if (s > foot_s && std::abs(p.v - f.last) <= d.reach) pts.push_back({p.u, p.v});
    }
  }
  LineFit2 plate = fitRows(pts);
  double span = 0;
  if (!pts.empty()) {
    const auto [lo, hi] = std::minmax_element(
        pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.x < b.x; });
    span = hi->x - lo->x;
  }
  const double width = d.flank[0].line.at(d.flank[0].last) + d.flank[1].line.at(d.flank[1].last);
  if (plate.points < 10 || span < 0.3 * width) {
    // Too little of the plate's edge in view to measure its direction: level through its rows.
    std::vector<double> rows;
    for (const auto& pt : pts) rows.push_back(pt.y);
    if (rows.size() < 3) {
      for (int side = 0; side < 2; ++side)
        if (d.foot[side].foot == Foot::plate) rows.push_back(d.flank[side].last + 0.5);
    }
    std::nth_element(rows.begin(), rows.begin() + rows.size() / 2, rows.end());
    plate = {rows[rows.size() / 2], 0, 0, static_cast<int>(rows.size())};
    lowerConfidence(b, 0.6, "too little of the plate's top edge beside the pile");
    b.notes.push_back("the plate's edge is short beside the pile: a camera roll is not measured");
  }
  if (plate.rms > 1)
    lowerConfidence(
        b, std::max(0.3, 1 - 0.3 * (plate.rms - 1)),
        "the plate's top edge is not straight (" + std::to_string(plate.rms) + " px rms)");
  for (int side = 0; side < 2; ++side) {
    const double v = meetRow(side == 0, d.flank[side].line, plate.p, plate.q);
    const cv::Point2d toe = sidePoint(side == 0, d.flank[side].line.at(v), v);
    (side == 0 ? b.left_px : b.right_px) = toe;
  }
  return b;
}

// A pipe (or pedestal) as wide as the pile's foot: the flanks end at its rim, where each flank
// line meets the line of the pipe's side below it.
BaseEstimate pipeBase(const Sides& d) {
  BaseEstimate b;
  b.method = BaseMethod::flank_end;
  b.confidence = 1;
  for (int side = 0; side < 2; ++side) {
    const SideLine& f = d.flank[side].line;
    const SideLine& w = d.foot[side].wall;
    const double v = (w.a - f.a) / (f.k - w.k);
    (side == 0 ? b.left_px : b.right_px) = sidePoint(side == 0, w.at(v), v);
    if (std::abs(v - d.flank[side].last) > 2 * d.reach)
      lowerConfidence(b, 0.3, "a flank does not end at the side of the base below it");
  }
  // The pipe's sides are vertical: they measure the camera's roll apart from the rim's corners.
  const double wall_du_dv = 0.5 * (d.foot[1].wall.k - d.foot[0].wall.k);
  const double roll_walls = -std::atan(wall_du_dv);
  const double roll_rim = std::atan2(b.right_px.y - b.left_px.y, b.right_px.x - b.left_px.x);
  if (std::abs(roll_walls - roll_rim) > 2 * units::deg)
    lowerConfidence(b, 0.4,
                    "the base's rim (" + degText(roll_rim) + ") and its sides (" +
                        degText(roll_walls) + ") disagree on the camera's roll");
  return b;
}

// The base not segmented with the pile: the toes, the median bottom edge of the outer
// `toe_fraction` of the pile's width on each side (they lie in the plane of the axis, unlike the
// front of the pile's foot, which projects lower when the camera looks down).
BaseEstimate toesBase(const std::vector<EdgePoint>& bottom, const cv::Rect& roi,
                      double toe_fraction) {
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  BaseEstimate b;
  b.method = BaseMethod::toes;
  b.confidence = 1;
  const double u0 = bottom.front().u, u1 = bottom.back().u;
  const double band = std::max(2.0, toe_fraction * (u1 - u0));
  std::vector<double> left, right;
  double max_v = 0;
  for (const EdgePoint& p : bottom) {
    if (p.u <= u0 + band) left.push_back(p.v);
    if (p.u >= u1 - band) right.push_back(p.v);
    max_v = std::max(max_v, p.v);
  }
  b.left_px = {u0 + 0.5 * band, median(left)};
  b.right_px = {u1 - 0.5 * band, median(right)};
  if (max_v >= roi.y + roi.height - 1.5)
    lowerConfidence(b, 0.3,
                    "the material reaches the bottom of the region of interest: the base may be "
                    "segmented with the pile, or the pile's foot is out of view");
  return b;
}

// Whether what widens the outline below a flank is a plate (or board) rather than the pile's own
// foot spreading out (a skirt of grains one or two grains high): the region's bottom edge beside
// the flank's foot lies at least 15 % of the pile's height (and 3 tolerances) below the foot,
// and either half the pile's height or more below it, or it reaches out by at least a quarter
// of the pile's width beyond the toe (or out of view).
bool thickPlate(const Sides& d, int side, const std::vector<EdgePoint>& bottom, double height) {
  const Flank& f = d.flank[side];
  const double foot_s = f.line.at(f.last) + d.tol;
  std::vector<double> depth;
  for (const EdgePoint& p : bottom) {
    const double s = side == 0 ? -p.u : p.u;
    if (s > foot_s && s <= foot_s + 0.5 * height) depth.push_back(p.v - f.last);
  }
  if (depth.size() < 3) return false;
  std::nth_element(depth.begin(), depth.begin() + depth.size() / 2, depth.end());
  const double thickness = depth[depth.size() / 2];
  if (thickness < std::max(3 * d.tol, 0.15 * height)) return false;
  if (thickness >= 0.5 * height) return true;  // far thicker than a skirt of grains
  // Or it reaches well beyond the toe: a quarter of the pile's width, or out of the frame.
  const SideOutline& o = d.o[side];
  double reach = -1e9;
  for (int v = f.last + 1; v <= std::min(o.last(), f.last + d.reach); ++v)
    if (!std::isnan(o.at(v))) reach = std::max(reach, o.at(v));
  const double width = d.flank[0].line.at(d.flank[0].last) + d.flank[1].line.at(d.flank[1].last);
  return reach >= o.edge - 1 || reach - f.line.at(f.last) >= 0.25 * width;
}

std::string sideName(int side) {
  return side == 0 ? "left" : "right";
}

}  // namespace

const char* baseMethodName(BaseMethod m) {
  switch (m) {
    case BaseMethod::given:
      return "given";
    case BaseMethod::width_jump:
      return "width_jump";
    case BaseMethod::flank_end:
      return "flank_end";
    case BaseMethod::toes:
      return "toes";
  }
  return "toes";
}

double BaseEstimate::rowAt(double u) const {
  const double du = right_px.x - left_px.x;
  if (std::abs(du) < 1e-9) return 0.5 * (left_px.y + right_px.y);
  return left_px.y + (u - left_px.x) * (right_px.y - left_px.y) / du;
}

BaseEstimate detectBase(const Segmentation& s, const std::vector<EdgePoint>& top,
                        const std::vector<EdgePoint>& bottom, const cv::Rect& roi,
                        const BaseDetectionOptions& options) {
  GT_ASSERT(!s.regions.empty() && !top.empty() && !bottom.empty());
  Sides d;
  std::tie(d.o[0], d.o[1]) = outlines(s, roi);
  if (d.o[0].top <= roi.y)
    GT_INPUT_ERROR(InputLocation{},
                   "the pile is cut by the top of the frame: its height and angles would be "
                   "wrong; photograph the whole pile (or widen --roi)");
  const int rows = static_cast<int>(d.o[0].s.size());
  const double width = top.back().u - top.front().u + 1;
  const int gap = std::max(3, static_cast<int>(0.04 * rows));
  // The outline's roughness is the grains' size, unknown: the tolerance of the flank lines
  // starts at 2 % of the region's size (2 px at least) and doubles, twice at most, until both
  // flanks are found (coarse grains).
  const double tol0 = std::max(2.0, 0.02 * std::min<double>(rows, width));
  // A flank: most of the rows from the top down to its end, spreading out by clearly more than
  // the tolerance (not a vertical side within a loose tolerance).
  auto isFlank = [&d](const Flank& f, int top) {
    return f.inliers >= std::max(8.0, 0.5 * (f.last - top)) &&
           f.line.k * (f.last - f.first) >= 3 * d.tol;
  };
  for (const double factor : {1.0, 2.0, 4.0}) {
    d.tol = tol0 * factor;
    for (int side = 0; side < 2; ++side) d.flank[side] = findFlank(d.o[side], d.tol, gap);
    if (isFlank(d.flank[0], d.o[0].top) && isFlank(d.flank[1], d.o[1].top)) break;
  }
  for (int side = 0; side < 2; ++side) {
    const Flank& f = d.flank[side];
    const int height = f.last - d.o[side].top;
    if (!isFlank(f, d.o[side].top))
      GT_INPUT_ERROR(InputLocation{},
                     "not a pile seen from the side: the material's outline has no straight "
                     "sloping flank on the " +
                         sideName(side) +
                         " (an empty rig, a drum, or no pile in the region of interest?)");
    if (std::abs(f.line.at(f.last) - d.o[side].edge) <= 2 * d.tol)
      GT_INPUT_ERROR(InputLocation{},
                     "the pile is cut by the " + sideName(side) +
                         " side of the frame: its foot is out of view, so its height, base "
                         "and angles would be wrong; photograph the whole pile (or widen --roi)");
    d.reach = std::max(d.reach, static_cast<int>(0.15 * height));
  }
  const double flank_height = std::max(d.flank[0].last, d.flank[1].last) - d.o[0].top;
  const double foot_width =
      d.flank[0].line.at(d.flank[0].last) + d.flank[1].line.at(d.flank[1].last);
  if (flank_height < 0.08 * foot_width)
    GT_INPUT_ERROR(InputLocation{},
                   "not a pile seen from the side: the material is a flat layer (" +
                       std::to_string(int(flank_height)) + " px high, " +
                       std::to_string(int(foot_width)) +
                       " px wide; an empty rig, or a base segmented without a pile?)");
  for (int side = 0; side < 2; ++side)
    d.foot[side] = footOf(d.o[side], d.flank[side], d.tol, d.reach);
  // A pile's two flanks come down to the same base (a roll of a few degrees apart).
  const double height = std::max(d.flank[0].last, d.flank[1].last) - d.o[0].top;
  const bool level_feet = std::abs(d.flank[0].last - d.flank[1].last) <= 0.25 * height;
  for (int side = 0; side < 2; ++side)
    if (d.foot[side].foot == Foot::plate && !thickPlate(d, side, bottom, height))
      d.foot[side].foot = Foot::toes;  // a skirt of the pile's own grains at its foot
  const Foot l = d.foot[0].foot, r = d.foot[1].foot;
  BaseEstimate b;
  if (l == Foot::plate || r == Foot::plate) {
    b = plateBase(d, top);
    if (l != r) lowerConfidence(b, 0.6, "the plate is seen beside one flank only");
  } else if (l == Foot::pipe && r == Foot::pipe) {
    b = pipeBase(d);
  } else {
    // Material hanging far below the flanks' ends (a pipe's lit side, a post, a vertical edge
    // below one flank only) is no part of the pile's foot: the toes are looked for above it.
    std::vector<EdgePoint> feet = bottom;
    const double deepest = std::max(d.flank[0].last, d.flank[1].last) + 2 * d.reach;
    std::erase_if(feet, [&](const EdgePoint& p) { return p.v > deepest; });
    const bool wide = feet.size() >= 3 && feet.back().u - feet.front().u >= 0.5 * foot_width;
    b = toesBase(wide ? feet : bottom, roi, options.toe_fraction);
    if (l != r) lowerConfidence(b, 0.7, "a vertical edge below one flank only");
  }
  if (!level_feet)
    lowerConfidence(b, 0.3,
                    "the two flanks end at rows " + std::to_string(d.flank[0].last) + " and " +
                        std::to_string(d.flank[1].last) + ", too far apart for one base");
  const double roll = std::atan2(b.right_px.y - b.left_px.y, b.right_px.x - b.left_px.x);
  if (std::abs(roll) > options.max_roll)
    lowerConfidence(b, 0.2, "the base line found is tilted by " + degText(roll));
  return b;
}

std::vector<EdgePoint> pileColumns(const std::vector<EdgePoint>& top, const BaseEstimate& base,
                                   const cv::Rect& roi) {
  if (base.method == BaseMethod::toes || top.empty()) return top;
  // A base given keeps every column, as measured before bases were found.
  if (base.method == BaseMethod::given) return top;
  std::vector<EdgePoint> out;
  const double lo = std::min(base.left_px.x, base.right_px.x);
  const double hi = std::max(base.left_px.x, base.right_px.x);
  for (const EdgePoint& p : top)
    if (p.u >= lo - 0.5 && p.u <= hi + 0.5) out.push_back(p);
  return out;
}

}  // namespace graintwin::vision
