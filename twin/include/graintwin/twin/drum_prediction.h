// The drum twin's prediction at other speeds (docs/twin.md, "Drum: predictions"): the dynamic
// angle the material predicts at each requested rpm, measured like the photo's (the
// time-averaged rendering through the same vision), with its uncertainty from a calibration's
// posterior: the drum is run at the material as given (the calibrated medians) and at each
// parameter's median +- one posterior standard deviation (sigma = 95 % interval / 3.92), the
// derivatives g_k = (A+ - A-) / 2 combined with the posterior's correlation C:
// u_posterior^2 = g^T C g; the runs' own scatter (the window's sample-to-sample standard
// deviation over sqrt(samples)) is added in quadrature. Without a posterior only the scatter.
#pragma once

#include <string>
#include <vector>

namespace graintwin::twin {

struct PosteriorParameter {
  std::string key;    // the --set key calibrated, e.g. "particle_particle.static_friction"
  double median = 0;  // in the key's unit
  double sigma = 0;   // one standard deviation, (hi95 - lo95) / 3.92
};

struct Posterior {
  std::vector<PosteriorParameter> parameters;
  std::vector<std::vector<double>> correlation;  // -, parameters x parameters
};

// calibration.json of `graintwin calibrate`. InputError naming the file when unreadable or not
// a calibration.
Posterior readPosterior(const std::string& calibration_json);

struct DrumPrediction {
  double rpm = 0;          // 1/min
  double angle = 0;        // rad, at the material as given
  double u_posterior = 0;  // rad, from the posterior (0 without one)
  double u_scatter = 0;    // rad, the run's own
  double u = 0;            // rad, both in quadrature
  int runs = 0;            // simulations behind it
};

// sqrt(g^T C g): g_k the prediction's change per posterior standard deviation of parameter k
// (rad), C the posterior's correlation.
double posteriorUncertainty(const std::vector<double>& g,
                            const std::vector<std::vector<double>>& correlation);

// "10 rpm: 36.21 +- 0.84 deg (posterior 0.80, scatter 0.25; 5 runs)".
std::string predictionText(const DrumPrediction& p);

}  // namespace graintwin::twin
