// The prediction's uncertainty from a posterior: sqrt(g^T C g) by hand, and calibration.json
// read (sigma = 95 % interval / 3.92) or refused with the file named.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "graintwin/core/error.h"
#include "graintwin/twin/drum_prediction.h"

using namespace graintwin;
using namespace graintwin::twin;
namespace fs = std::filesystem;

TEST_CASE("drum prediction: posterior uncertainty sqrt(g^T C g)", "[twin][drum]") {
  // g = (2, 1): independent 2^2 + 1^2 = 5; correlation -0.5: 5 - 2 * 0.5 * 2 * 1 = 3.
  CHECK(posteriorUncertainty({2, 1}, {{1, 0}, {0, 1}}) == Approx(std::sqrt(5.0)));
  CHECK(posteriorUncertainty({2, 1}, {{1, -0.5}, {-0.5, 1}}) == Approx(std::sqrt(3.0)));
  CHECK(posteriorUncertainty({2, -1}, {{1, 1}, {1, 1}}) == Approx(1.0));
}

TEST_CASE("drum prediction: calibration.json read, bad files refused", "[twin][drum]") {
  const fs::path dir = fs::temp_directory_path() / "graintwin-test-drum-prediction";
  fs::create_directories(dir);
  {
    std::ofstream f(dir / "calibration.json");
    f << R"({"parameters": [{"key": "mu_s", "median": 0.4, "interval95": [0.3, 0.692]}],
             "correlation": [[1]]})";
  }
  const Posterior p = readPosterior((dir / "calibration.json").string());
  REQUIRE(p.parameters.size() == 1);
  CHECK(p.parameters[0].key == "mu_s");
  CHECK(p.parameters[0].sigma == Approx(0.1));
  {
    std::ofstream f(dir / "bad.json");
    f << R"({"parameters": [{"key": "mu_s", "median": 0.4, "interval95": [0.3, 0.5]}],
             "correlation": [[1, 0]]})";
  }
  CHECK_THROWS_AS(readPosterior((dir / "bad.json").string()), InputError);
  {
    std::ofstream f(dir / "notjson.json");
    f << "metrics";
  }
  CHECK_THROWS_WITH(readPosterior((dir / "notjson.json").string()),
                    Catch::Contains("not a calibration.json"));
  fs::remove_all(dir);
}
