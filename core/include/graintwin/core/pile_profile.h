// A pile's side-view profile and the observables read off it, the same for lab images and
// simulations (keys of shared/reference/observables.md). SI inside: metres and radians.
#pragma once

#include <string>
#include <vector>

namespace graintwin {

// Surface height against horizontal position on a uniform grid.
struct PileProfile {
  std::vector<double> x;  // m, horizontal position; relative to the pile axis once centred
  std::vector<double> h;  // m, surface height above the base at x (0 where there is no material)

  size_t size() const { return x.size(); }
  bool empty() const { return x.empty(); }
};

// Line fit to one flank over the fit window.
struct FlankFit {
  double angle = 0;         // rad, angle of the flank to the horizontal (positive for a pile)
  double angle_stderr = 0;  // rad, standard error of `angle` from the residuals of the fit
  double slope = 0;         // -, dh/dx of the fitted line
  double intercept = 0;     // m, height of the fitted line at x = 0
  double x_min = 0, x_max = 0;  // m, horizontal extent of the points used
  int points = 0;           // number of profile points in the window
  bool valid = false;       // false when fewer than 3 points fall in the window
};

// The window of the flank fit: heights between `low` and `high` fractions of the pile height.
struct FlankWindow {
  double low = 0.15;   // -, fraction of the pile height, in [0, high)
  double high = 0.85;  // -, fraction of the pile height, in (low, 1]
};

struct PileObservables {
  double pile_height = 0;    // m, highest point of the profile above the base
  double base_diameter = 0;  // m, width of the region where h > 0
  double axis_x = 0;         // m, the pile axis (silhouette centre of mass) in the input's frame
  FlankFit left, right;      // flank fits (left: x < axis)
  double angle_of_repose = 0;   // rad, mean of the two flank angles
  double angle_fit_stderr = 0;  // rad, combined standard error: sqrt(sl^2 + sr^2) / 2
  std::vector<std::string> warnings;  // poor fits, too few points, asymmetric flanks
};

// x of the silhouette's centre of mass: integral x h dx / integral h dx.
double silhouetteAxis(const PileProfile& profile);
// The profile with x shifted so the silhouette axis is at 0.
PileProfile centredOnAxis(const PileProfile& profile);
// Least-squares line through the points of one flank (x < 0 left, x > 0 right of `axis_x`)
// whose height lies in the window; angle = atan(|slope|).
FlankFit fitFlank(const PileProfile& profile, double axis_x, double pile_height, bool left,
                  const FlankWindow& window);
// All pile observables of a profile (heights above the base, base at h = 0).
PileObservables measurePile(const PileProfile& profile, const FlankWindow& window = {});

}  // namespace graintwin
