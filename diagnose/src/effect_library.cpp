#include "graintwin/diagnose/effect_library.h"

#include <Eigen/Dense>
#include <algorithm>
#include <sstream>

#include "graintwin/core/config.h"
#include "graintwin/core/error.h"
#include "graintwin/sim/rigs/rig_file.h"

namespace graintwin::diagnose {

namespace {

using calibrate::ParameterRange;
using sim::CohesionModelKind;
using sim::RollingModelKind;

// The moves in the Quantity enum's order: flank angle, pile height, bulk density, column
// collapse, flow rate, discharge time, discharged mass, arrival time, drained angle. A 2: the
// quantity moves about twice as far (in its own sigma) as a 1 of the same effect; cohesion
// raises a small slump's cap about twice as fast as its flank angle against rolling friction
// (washed coal in slump-small: C_e 0 -> 3e6 J/m^3 gave +7 deg and +25 mm, mu_r 0.1 -> 0.5
// +18 deg and +36 mm).
using Moves = std::array<int, kQuantityCount>;

ParameterRange range(const std::string& key, double lo, double hi, bool log = false) {
  return ParameterRange{key, lo, hi, log, "effect library"};
}

// The library's own shapes (clumps of spheres, volume-equivalent radius from the size
// distribution): an elongated dimer and a flat triangle, half each.
constexpr const char* kLibraryShapes = R"(
# Added by graintwin diagnose: the library's clump shapes (docs/diagnose.md).
[[particles.shape]]
fraction = 0.5
[particles.shape.clump]
name = "dimer"
[[particles.shape.clump.sphere]]
center_m = [-0.3, 0, 0]
radius_m = 0.5
[[particles.shape.clump.sphere]]
center_m = [0.3, 0, 0]
radius_m = 0.5

[[particles.shape]]
fraction = 0.5
[particles.shape.clump]
name = "triangle"
[[particles.shape.clump.sphere]]
center_m = [0.35, 0, 0]
radius_m = 0.45
[[particles.shape.clump.sphere]]
center_m = [-0.175, 0.303, 0]
radius_m = 0.45
[[particles.shape.clump.sphere]]
center_m = [-0.175, -0.303, 0]
radius_m = 0.45
)";

EffectChange rollingResistance(const ModelFacts& m, std::string& why_not) {
  const std::string key = "particle_particle.rolling_friction";
  if (m.material.rolling_model != RollingModelKind::none && m.isFree(key)) {
    why_not = "the model calibrates " + key + " already";
    return {};
  }
  EffectChange c;
  if (m.material.rolling_model == RollingModelKind::none)
    c.switches.push_back("contact_models.rolling_model=edem");
  c.parameters.push_back(range(key, 0.01, 0.5));
  return c;
}

EffectChange linearCohesion(const ModelFacts& m, std::string& why_not) {
  if (m.material.cohesion_model != CohesionModelKind::none) {
    why_not = "the model has a cohesion model already";
    return {};
  }
  EffectChange c;
  c.switches.push_back("contact_models.cohesion_model=linear");
  // At the file's youngs_modulus_pa (docs/rigs.md): the seed's moist coal is 1.75e6-3e6.
  c.parameters.push_back(range("particle_particle.cohesion_energy_density_j_m3", 1e5, 1e7, true));
  return c;
}

EffectChange liquidBridge(const ModelFacts& m, std::string& why_not) {
  if (m.material.cohesion_model != CohesionModelKind::none) {
    why_not = "the model has a cohesion model already";
    return {};
  }
  EffectChange c;
  c.switches.push_back("contact_models.cohesion_model=capillary");
  c.switches.push_back("particle_particle.surface_tension_n_m=0.072");
  c.switches.push_back("particle_boundary.surface_tension_n_m=0");  // bridges between grains
  // Liquid content, wet basis: the bridges' volume follows it (Willett's force, its rupture gap).
  c.parameters.push_back(range("particle_particle.moisture_content_wb", 0.002, 0.15, true));
  return c;
}

EffectChange particleShape(const ModelFacts& m, std::string& why_not) {
  if (!m.material.shapes.empty()) {
    why_not = "the model's particles are clumps already";
    return {};
  }
  EffectChange c;
  c.switches.push_back("particles.kind=clumps");
  if (m.material.defined_shapes.empty()) c.appended_toml = kLibraryShapes;
  return c;  // no strength: the shape is the change
}

EffectChange wallFriction(const ModelFacts& m, std::string& why_not) {
  const std::string key = "particle_boundary.static_friction";
  if (m.isFree(key)) {
    why_not = "the model calibrates " + key + " already";
    return {};
  }
  EffectChange c;
  c.parameters.push_back(range(key, 0.05, 1.0));
  return c;
}

EffectChange wallRollingFriction(const ModelFacts& m, std::string& why_not) {
  const std::string key = "particle_boundary.rolling_friction";
  if (m.isFree(key)) {
    why_not = "the model calibrates " + key + " already";
    return {};
  }
  if (m.material.rolling_model == RollingModelKind::none) {
    why_not = "the model has no rolling model (rolling resistance adds one first)";
    return {};
  }
  EffectChange c;
  c.parameters.push_back(range(key, 0.01, 0.5));
  return c;
}

EffectChange restitution(const ModelFacts& m, std::string& why_not) {
  const std::string key = "particle_particle.restitution";
  if (m.isFree(key)) {
    why_not = "the model calibrates " + key + " already";
    return {};
  }
  EffectChange c;
  c.parameters.push_back(range(key, 0.2, 0.9));
  return c;
}

EffectChange sizeWidth(const ModelFacts& m, std::string& why_not) {
  const std::string key = "particles.size.std_radius_m";
  const auto& size = m.material.size;
  if (size.kind != sim::SizeDistributionDef::Kind::normal) {
    why_not = "only a normal size distribution's width is calibrated";
    return {};
  }
  if (m.isFree(key)) {
    why_not = "the model calibrates " + key + " already";
    return {};
  }
  // The file's sizes are measured ones, before size_scale.
  const double mean = size.mean_radius / m.material.size_scale;
  EffectChange c;
  std::ostringstream lo, hi;
  lo.precision(17);
  hi.precision(17);
  lo << "particles.size.min_radius_m=" << 0.4 * mean;
  hi << "particles.size.max_radius_m=" << 1.6 * mean;
  c.switches = {lo.str(), hi.str()};
  c.parameters.push_back(range(key, 0.02 * mean, 0.4 * mean));
  return c;
}

std::vector<Effect> makeLibrary() {
  //                    angle height dens  col  flow  t_dis m_dis arriv drained
  return {
      {"linear_cohesion", "linear cohesion (EDEM V1)",
       "a pull between touching grains growing with their overlap (moisture, fines): piles "
       "stand steeper and taller (the cap more than the flanks: a cohesive cap stands), pack "
       "looser, columns stand, flow slows and leaves more behind",
       Moves{+1, +2, -1, -1, -1, +1, -1, 0, +1}, linearCohesion},
      {"rolling_resistance", "rolling resistance",
       "a torque resisting the grains' rolling (shape, asperities): piles steeper and taller, "
       "looser, flow a little slower; columns still fall",
       Moves{+1, +1, -1, 0, -1, +1, 0, 0, +1}, rollingResistance},
      {"liquid_bridge", "liquid bridge (Willett capillary)",
       "pendular water bridges pulling grains together across a gap until they rupture: as "
       "cohesion, and acting before contact",
       Moves{+1, +2, -1, -1, -1, +1, -1, 0, +1}, liquidBridge},
      {"particle_wall_friction", "particle-to-wall friction as its own parameter",
       "the walls' friction differs from the grains' (another wall material): the hopper's "
       "walls hold the bed back, flow slows, the crater steepens",
       Moves{0, 0, 0, 0, -1, +1, -1, 0, +1}, wallFriction},
      {"particle_wall_rolling_friction", "particle-to-wall rolling friction as its own parameter",
       "the grains roll less freely on the walls than on each other: flow slows a little",
       Moves{0, 0, 0, 0, -1, +1, 0, 0, 0}, wallRollingFriction},
      {"particle_shape", "particle shape (clumps)",
       "non-spherical grains (the material's clumps, or the library's dimer and triangle) "
       "interlock: steeper, looser piles, slower flow",
       Moves{+1, +1, -1, 0, -1, +1, -1, 0, +1}, particleShape},
      {"restitution", "restitution as a free parameter",
       "bouncier grains spread further: flatter, lower piles and drained craters",
       Moves{-1, -1, 0, 0, 0, 0, 0, 0, -1}, restitution},
      {"size_distribution_width", "size distribution width",
       "a wider spread of sizes fills the voids: denser packing", Moves{0, 0, +1, 0, 0, 0, 0, 0, 0},
       sizeWidth},
  };
}

}  // namespace

const std::vector<Effect>& effectLibrary() {
  static const std::vector<Effect> library = makeLibrary();
  return library;
}

const Effect& effectById(const std::string& id) {
  for (const auto& e : effectLibrary())
    if (e.id == id) return e;
  throw Error("no effect '" + id + "' in the library", GT_CODE_LOCATION);
}

ModelFacts modelFacts(const calibrate::CampaignSpec& spec) {
  ModelFacts m;
  m.path = spec.material;
  std::vector<std::string> material_overrides;
  for (const auto& f : spec.fixed) {
    const std::string key = sim::rigs::expandKeyAlias(f.substr(0, f.find('=')));
    m.fixed_keys.insert(key);
    const size_t dot = key.find('.');
    if (dot != std::string::npos && sim::rigs::isMaterialTable(key.substr(0, dot)))
      material_overrides.push_back(key + f.substr(f.find('=')));
  }
  for (const auto& p : spec.parameters) m.free_keys.insert(sim::rigs::expandKeyAlias(p.key));
  m.material = sim::rigs::readMaterialSet(ConfigTable::fromFile(spec.material, material_overrides));
  return m;
}

SignatureMatch matchSignature(const Effect& effect, const Signature& signature) {
  SignatureMatch m;
  for (const auto& item : signature.items) {
    if (item.sign == 0) continue;
    const int move = effect.moves[static_cast<size_t>(item.quantity)];
    const double weight = std::abs(item.residual.z);
    if (move * item.sign < 0) m.explained += weight;
    if (move * item.sign > 0) m.contradicted += weight;
  }
  return m;
}

SignatureMatch matchSignature(const Effect& effect, const Signature& signature,
                              const calibrate::Sensitivities& model) {
  const auto n = static_cast<Eigen::Index>(signature.items.size());
  const auto d = model.jacobian.cols();
  Eigen::VectorXd moves(n), z(n);
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(n, d);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& item = signature.items[static_cast<size_t>(i)];
    moves[i] = effect.moves[static_cast<size_t>(item.quantity)];
    z[i] = item.residual.z;
    const std::string name = item.residual.recording + "." + item.residual.observable;
    for (size_t k = 0; k < model.observables.size(); ++k)
      if (model.observables[k] == name) s.row(i) = model.jacobian.row(static_cast<Eigen::Index>(k));
  }
  SignatureMatch m;
  if (moves.norm() == 0) return m;
  const Eigen::VectorXd left =
      d > 0 ? Eigen::VectorXd(moves - s * s.completeOrthogonalDecomposition().solve(moves)) : moves;
  if (left.norm() < 0.1 * moves.norm()) return m;
  const double removable = -z.dot(left) / left.norm();
  (removable > 0 ? m.explained : m.contradicted) = std::abs(removable);
  return m;
}

std::vector<Candidate> rankCandidates(const ModelFacts& model, const Signature& signature,
                                      const calibrate::Sensitivities* sensitivities) {
  std::vector<Candidate> applicable, not_applicable;
  for (const auto& e : effectLibrary()) {
    Candidate c;
    c.effect = &e;
    c.change = e.change(model, c.why_not);
    c.match =
        sensitivities ? matchSignature(e, signature, *sensitivities) : matchSignature(e, signature);
    (c.why_not.empty() ? applicable : not_applicable).push_back(c);
  }
  std::stable_sort(
      applicable.begin(), applicable.end(),
      [](const Candidate& a, const Candidate& b) { return a.match.score() > b.match.score(); });
  applicable.insert(applicable.end(), not_applicable.begin(), not_applicable.end());
  return applicable;
}

namespace {

const char* moveWord(int m) {
  return m > 0 ? "raises it" : m < 0 ? "lowers it" : "hardly moves it";
}

}  // namespace

std::string separatingRecording(const Effect& a, const Effect& b,
                                const std::set<std::string>& rigs_present) {
  std::vector<std::string> absent, present;
  for (int q = 0; q < kQuantityCount; ++q) {
    const int ma = a.moves[static_cast<size_t>(q)], mb = b.moves[static_cast<size_t>(q)];
    if ((ma > 0) - (ma < 0) == (mb > 0) - (mb < 0)) continue;  // the same sign
    const Quantity quantity = static_cast<Quantity>(q);
    const std::string rig = quantityRig(quantity);
    std::string text = "a " + rig + " recording's " + quantityName(quantity) + " (" + a.name + " " +
                       moveWord(ma) + ", " + b.name + " " + moveWord(mb) + ")";
    (rigs_present.count(rig) ? present : absent).push_back(text);
  }
  const auto& list = absent.empty() ? present : absent;
  if (list.empty())
    return "no observable of the slump or hopper rigs moves them differently: only a recording "
           "where their strengths differ in effect (another moisture or packing, a longer "
           "settling) would separate them";
  std::string s = list.front();
  for (size_t k = 1; k < std::min<size_t>(list.size(), 3); ++k) s += "; or " + list[k];
  return s;
}

}  // namespace graintwin::diagnose
