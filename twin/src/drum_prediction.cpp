#include "graintwin/twin/drum_prediction.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "graintwin/core/error.h"
#include "graintwin/core/units.h"

namespace graintwin::twin {

Posterior readPosterior(const std::string& path) {
  std::ifstream in(path);
  if (!in) GT_INPUT_ERROR((InputLocation{path, 0, 0, "--posterior"}), "cannot read the file");
  Posterior p;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    for (const auto& q : j.at("parameters")) {
      const auto& i95 = q.at("interval95");
      p.parameters.push_back({q.at("key").get<std::string>(), q.at("median").get<double>(),
                              (i95.at(1).get<double>() - i95.at(0).get<double>()) / 3.92});
    }
    for (const auto& row : j.at("correlation"))
      p.correlation.push_back(row.get<std::vector<double>>());
  } catch (const nlohmann::json::exception& e) {
    GT_INPUT_ERROR((InputLocation{path, 0, 0, "--posterior"}),
                   std::string("not a calibration.json of graintwin calibrate: ") + e.what());
  }
  const size_t n = p.parameters.size();
  bool square = p.correlation.size() == n;
  for (const auto& row : p.correlation) square = square && row.size() == n;
  if (n == 0 || !square)
    GT_INPUT_ERROR((InputLocation{path, 0, 0, "correlation"}),
                   "expected parameters and their square correlation matrix");
  return p;
}

double posteriorUncertainty(const std::vector<double>& g,
                            const std::vector<std::vector<double>>& c) {
  GT_ASSERT(c.size() == g.size());
  double sum = 0;
  for (size_t i = 0; i < g.size(); ++i)
    for (size_t j = 0; j < g.size(); ++j) sum += g[i] * c[i][j] * g[j];
  return std::sqrt(std::max(0.0, sum));
}

std::string predictionText(const DrumPrediction& p) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "%g rpm: dynamic angle %.2f +- %.2f deg (posterior %.2f, scatter %.2f; %d runs)",
                p.rpm, p.angle / units::deg, p.u / units::deg, p.u_posterior / units::deg,
                p.u_scatter / units::deg, p.runs);
  return buf;
}

}  // namespace graintwin::twin
