// The winner and the ties (diagnose/judgement.h), and the diagnosis' own file and checks
// (diagnose/diagnosis_spec.h).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <catch2/catch.hpp>

#include "../input_error_of.h"
#include "graintwin/diagnose/diagnosis_spec.h"
#include "graintwin/diagnose/judgement.h"

using namespace graintwin;
using namespace graintwin::diagnose;
namespace fs = std::filesystem;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

TEST_CASE("judgement: the threshold is 2 or the chi-square's spread", "[diagnose]") {
  CHECK(separationThreshold(1) == 2.0);
  CHECK(separationThreshold(2) == 2.0);
  CHECK(separationThreshold(8) == Approx(4.0));
  CHECK(separationThreshold(18) == Approx(6.0));
}

TEST_CASE("judgement: the winner, its ties, and no winner", "[diagnose]") {
  // 4 residuals: threshold 2.83. A gap of 40 falls to 5 (cohesion) and 6.5 (liquid bridge):
  // tied; 30 is not; a NaN (a twin without an observable) is not compared.
  Judgement j = judgeCandidates({5.0, 6.5, 30.0, kNaN}, 40.0, 4);
  CHECK(j.winner == 0);
  REQUIRE(j.not_separable.size() == 1);
  CHECK(j.not_separable[0] == 1);
  CHECK(j.threshold == Approx(std::sqrt(8.0)));
  // 8 residuals: threshold 4; 9 against 5 is 4 apart: separable (ties are strictly closer).
  j = judgeCandidates({9.0, 5.0}, 40.0, 8);
  CHECK(j.winner == 1);
  CHECK(j.not_separable.empty());
  // The best gains less than the threshold over the model without it: no winner.
  j = judgeCandidates({13.3}, 15.7, 4);
  CHECK(j.winner == -1);
  CHECK(judgeCandidates({kNaN, kNaN}, 40.0, 4).winner == -1);
  CHECK(judgeCandidates({}, 40.0, 4).winner == -1);
}

TEST_CASE("diagnosis spec: the budget's shares, the checks, the file round trip", "[diagnose]") {
  DiagnosisSpec s;
  s.model.recordings = {"/nonexistent/rec"};
  s.model.material = "/nonexistent/model.toml";
  s.model.parameters = {{"particle_particle.rolling_friction", 0.02, 0.5, false, "--param 1"}};
  s.model.start_runs = 4;
  s.model.replicates = 2;
  s.budget = 36;
  s.candidates = 2;
  CHECK(campaignShare(s) == 12);
  CHECK_NOTHROW(checkDiagnosisSpec(s));
  s.budget = 17;  // shares of 5: below the 4 start runs and 2 replicates
  const std::string low = testing::inputErrorOf([&] { checkDiagnosisSpec(s); }).what();
  CHECK(low.find("--budget") != std::string::npos);
  CHECK(low.find("give at least 18") != std::string::npos);
  s.budget = 36;
  s.alpha = 0.5;
  CHECK(std::string(testing::inputErrorOf([&] { checkDiagnosisSpec(s); }).what()).find("--alpha") !=
        std::string::npos);
  s.alpha = 0.05;
  s.rounds = 3;
  const fs::path path = fs::temp_directory_path() / "graintwin-diagnose-spec.toml";
  std::ofstream(path) << diagnosisFileText(s);
  DiagnosisSpec back;
  readDiagnosisFile(path.string(), back);
  CHECK(back.budget == 36);
  CHECK(back.candidates == 2);
  CHECK(back.rounds == 3);
  CHECK(back.alpha == 0.05);
  std::ofstream(path) << diagnosisFileText(s) << "extra = 1\n";
  CHECK(std::string(testing::inputErrorOf([&] { readDiagnosisFile(path.string(), back); }).what())
            .find("extra") != std::string::npos);
  fs::remove(path);
}
