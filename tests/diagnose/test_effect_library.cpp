// The residual signature and the effect library (diagnose/signature.h, effect_library.h): the
// words and signs of a signature, which effects apply to a model, their ranking by the
// signature, every entry's material change read back by the material reader, and what would
// separate two effects.
#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "graintwin/core/config.h"
#include "graintwin/diagnose/effect_library.h"
#include "graintwin/diagnose/residuals.h"
#include "graintwin/diagnose/signature.h"

using namespace graintwin;
using namespace graintwin::diagnose;
namespace fs = std::filesystem;

namespace {

const std::string kDry =
    std::string(GRAINTWIN_SOURCE_DIR) + "/datasets/materials/washed-coal-dry.toml";

calibrate::CampaignSpec dryModel(const std::string& free_key) {
  calibrate::CampaignSpec s;
  s.material = kDry;
  s.parameters = {{free_key, 0.02, 0.5, false, "test"}};
  return s;
}

// A moist pile seen by a dry model: the flanks and the cap too low.
Signature lowPile() {
  return residualSignature({{"slump", "angle_left_difference_deg", "deg", 22, 30, 1.5, -5.3},
                            {"slump", "angle_right_difference_deg", "deg", 23, 30, 1.5, -4.7},
                            {"slump", "pile_height_error_rel", "mm", 20, 31, 2, -5.5},
                            {"slump", "column_failed_mismatch", "-", 1, 1, 0.5, 0}});
}

}  // namespace

TEST_CASE("normalised residuals: z from the twin's uncertainty and the campaign's scatter",
          "[diagnose]") {
  calibrate::RecordingResult twin;
  twin.values["angle_left_difference_deg"] = {24.0, 27.0, 0.8, "deg"};
  twin.values["pile_height_error_rel"] = {21.0, 20.0, 0.5, "mm"};
  const std::vector<calibrate::Target> targets{{"rec.angle_left_difference_deg", 27.0, 0.8, 0.6},
                                               {"rec.pile_height_error_rel", 20.0, 0.5, 1.2},
                                               {"rec.bulk_density_error_rel", 700, 10, 5}};
  const auto r = normalisedResiduals(targets, {"rec"}, {twin});
  REQUIRE(r.size() == 2);  // the twin gave no bulk density
  CHECK(r[0].sigma == Approx(1.0));
  CHECK(r[0].z == Approx(-3.0));
  CHECK(r[1].sigma == Approx(1.3));
  CHECK(r[1].z == Approx(1 / 1.3));
  CHECK(gap(r) == Approx(9 + 1 / 1.69));
}

TEST_CASE("signature: significant residuals in words, with their places and signs", "[diagnose]") {
  const Signature s = lowPile();
  REQUIRE(s.items.size() == 4);
  CHECK(s.items[0].quantity == Quantity::flank_angle);
  CHECK(s.items[0].sign == -1);
  CHECK(s.items[2].quantity == Quantity::pile_height);
  CHECK(s.items[3].sign == 0);
  CHECK(s.text.find("slump: the left flank angle is 8 deg too low (5.3 sigma") !=
        std::string::npos);
  CHECK(s.text.find("pile height (the cap) is 11 mm too low") != std::string::npos);
  CHECK(s.text.find("column") == std::string::npos);  // within the noise: not in the words
  CHECK(quantityOf("pile_below.angle_left_difference_deg") == Quantity::flank_angle);
  CHECK_FALSE(quantityOf("profile_rmse_mm"));
  CHECK(residualSignature({{"a", "angle_left_difference_deg", "deg", 30, 30.5, 1, -0.5}})
            .text.find("nowhere") == 0);
}

TEST_CASE("effect library: what applies to a dry model calibrating mu_r, ranked by the signature",
          "[diagnose]") {
  const ModelFacts facts = modelFacts(dryModel("mu_r"));
  CHECK(facts.isFree("particle_particle.rolling_friction"));
  const auto ranked = rankCandidates(facts, lowPile());
  REQUIRE(ranked.size() == effectLibrary().size());
  // Raising piles: cohesion and the shape explain all 15.5 sigma; restitution contradicts.
  CHECK(ranked[0].effect->id == "linear_cohesion");
  CHECK(ranked[0].match.explained == Approx(15.5));
  CHECK(ranked[0].match.plausible());
  bool rolling_listed_as_not_applying = false;
  for (const auto& c : ranked) {
    if (c.effect->id == "restitution") {
      CHECK(c.match.contradicted == Approx(15.5));
      CHECK_FALSE(c.match.plausible());
    }
    if (c.effect->id == "particle_wall_friction") CHECK_FALSE(c.match.plausible());
    if (c.effect->id == "rolling_resistance") {
      rolling_listed_as_not_applying = !c.why_not.empty();
      CHECK(c.why_not.find("calibrates particle_particle.rolling_friction") != std::string::npos);
    }
  }
  CHECK(rolling_listed_as_not_applying);
}

TEST_CASE("effect library: rolling resistance for a model without a rolling model", "[diagnose]") {
  calibrate::CampaignSpec s = dryModel("mu_s");
  s.fixed = {"contact_models.rolling_model=none"};
  const ModelFacts facts = modelFacts(s);
  std::string why;
  const EffectChange c = effectById("rolling_resistance").change(facts, why);
  CHECK(why.empty());
  REQUIRE(c.switches.size() == 1);
  CHECK(c.switches[0] == "contact_models.rolling_model=edem");
  REQUIRE(c.parameters.size() == 1);
  CHECK(c.parameters[0].key == "particle_particle.rolling_friction");
  effectById("particle_wall_rolling_friction").change(facts, why);
  CHECK(why.find("no rolling model") != std::string::npos);
}

TEST_CASE("effect library: every applicable entry's material file reads", "[diagnose]") {
  const ModelFacts facts = modelFacts(dryModel("mu_r"));
  const fs::path dir = fs::temp_directory_path() / "graintwin-diagnose-library";
  fs::create_directories(dir);
  int applied = 0;
  for (const auto& e : effectLibrary()) {
    std::string why;
    const EffectChange c = e.change(facts, why);
    if (!why.empty()) continue;
    ++applied;
    INFO(e.id);
    // The change, then its parameters at both ends of their ranges.
    for (int end = 0; end < 2; ++end) {
      std::vector<std::string> keys = c.switches;
      for (const auto& p : c.parameters) {
        std::ostringstream v;
        v.precision(17);
        v << p.key << "=" << (end ? p.hi : p.lo);
        keys.push_back(v.str());
      }
      const std::string path = (dir / (e.id + ".toml")).string();
      std::ofstream(path) << ConfigTable::fromFile(kDry, keys).toToml() << c.appended_toml;
      const ConfigTable root = ConfigTable::fromFile(path);
      const auto m = sim::rigs::readMaterialSet(root);
      CHECK_NOTHROW(root.finish());
      if (e.id == "linear_cohesion") CHECK(m.cohesion_model == sim::CohesionModelKind::linear);
      if (e.id == "liquid_bridge") {
        CHECK(m.cohesion_model == sim::CohesionModelKind::capillary);
        CHECK(m.particle_particle.moisture_content == Approx(end ? 0.15 : 0.002));
        CHECK(m.particle_boundary.surface_tension == 0);
      }
      if (e.id == "particle_shape") CHECK(m.shapes.size() == 2);
      if (e.id == "size_distribution_width")
        CHECK(m.size.std_radius == Approx((end ? 0.4 : 0.02) * 0.625e-3 * 4));
    }
  }
  CHECK(applied == 7);  // all but rolling resistance (mu_r is calibrated already)
  fs::remove_all(dir);
}

TEST_CASE("effect library: what would separate two effects", "[diagnose]") {
  const auto& cohesion = effectById("linear_cohesion");
  const auto& rolling = effectById("rolling_resistance");
  const std::string slump_only = separatingRecording(cohesion, rolling, {"slump"});
  // The column collapse is the slump's, so with a slump at hand a hopper is asked for.
  CHECK(slump_only.find("a hopper recording's discharged mass (linear cohesion (EDEM V1) "
                        "lowers it, rolling resistance hardly moves it)") == 0);
  const std::string both = separatingRecording(cohesion, rolling, {"slump", "hopper"});
  CHECK(both.find("column collapse") != std::string::npos);
  CHECK(
      separatingRecording(cohesion, effectById("liquid_bridge"), {"slump"}).find("no observable") ==
      0);
  CHECK_THROWS(effectById("no_such_effect"));
}

TEST_CASE("signature match after the model's refit: only the moves outside its span count",
          "[diagnose]") {
  // The model's mu_r raises the angle twice as fast as the height (in sigma); after its fit the
  // angle is 2.5 sigma high and the height 3 sigma low: mu_r cannot do both.
  const Signature sig =
      residualSignature({{"s", "angle_left_difference_deg", "deg", 32.5, 30, 1, 2.5},
                         {"s", "pile_height_error_rel", "mm", 24, 30, 2, -3.0}});
  calibrate::Sensitivities model{{"s.angle_left_difference_deg", "s.pile_height_error_rel"},
                                 Eigen::MatrixXd(2, 1)};
  model.jacobian << 2, 1;
  // Cohesion's moves (+1, +2: the cap faster than the flanks) less their projection:
  // (-0.6, 1.2); it removes -(2.5 x -0.6 - 3 x 1.2) / |(-0.6, 1.2)| = 3.80 sigma.
  const SignatureMatch c = matchSignature(effectById("linear_cohesion"), sig, model);
  CHECK(c.explained == Approx(1.7 / std::sqrt(0.2)));
  CHECK(c.contradicted == 0);
  CHECK(c.plausible());
  const SignatureMatch r = matchSignature(effectById("restitution"), sig, model);
  CHECK(r.contradicted == Approx(1.7 / std::sqrt(0.2)));
  CHECK_FALSE(r.plausible());
  // By signs alone cohesion explains the height and contradicts the angle: 0.5 sigma net.
  CHECK(matchSignature(effectById("linear_cohesion"), sig).score() == Approx(0.5));
  // Moves parallel to the model's own (rolling resistance's (+1, +1) against S = (1, 1)):
  // nothing new.
  model.jacobian << 1, 1;
  const SignatureMatch p = matchSignature(effectById("rolling_resistance"), sig, model);
  CHECK(p.explained == 0);
  CHECK(p.contradicted == 0);
}
