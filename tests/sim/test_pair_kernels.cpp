// The pair contacts in lanes (sim/src/pair_kernels.h) at every lane width this build and
// processor offer: the same bits as the scalar contact law (ContactEvaluator::evaluate, as the
// pair pass calls it) for every contact of a batch with tails, two materials, springs with and
// without history and out of the tangent plane, sliding and sticking, separating fast with the
// normal-force limit on and off, with EDEM rolling or none and linear cohesion or none.
#include <catch2/catch.hpp>

#include <cstring>
#include <random>
#include <vector>

#include "body_kernels.h"
#include "pair_kernels.h"

using namespace graintwin;
using namespace graintwin::sim;

namespace {

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}
bool sameBits(const Vec3& a, const Vec3& b) {
  return sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.z, b.z);
}

// Pairs (2k, 2k + 1) in contact, slot k, of random sizes, overlaps, motions and histories.
struct PairScene {
  ParticleArrays p;
  NeighborList nl;
  std::vector<InteractionCoefficients> coefficients;  // 2 x 2 materials
  PairContactBatch batch;
};

PairScene randomPairs(int pairs) {
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto unit = [&] {
    const Vec3 v{u(rng), u(rng), u(rng)};
    return v * (1.0 / norm(v));
  };
  PairScene s;
  for (int k = 0; k < pairs; ++k) {
    const double ri = 2e-3 * (1.25 + u(rng)), rj = 2e-3 * (1.25 + u(rng));
    const Vec3 n = unit();
    const double delta = 1e-5 * (1.05 + u(rng));
    const Vec3 xi{u(rng), u(rng), u(rng)};
    const Vec3 xj = xi - n * (ri + rj - delta);
    // Every fifth pair separates fast (the damping pulls: the limit acts where it is on).
    const double approach = k % 5 == 0 ? -3.0 : 0.3 * u(rng);
    const Vec3 vi = unit() * 0.2 - n * (0.5 * approach), vj = unit() * 0.2 + n * (0.5 * approach);
    s.p.add(2 * k, xi, vi, unit() * 50.0, ri, 1430, k % 2, false);
    s.p.add(2 * k + 1, xj, vj, unit() * 50.0, rj, 2500, (k / 3) % 2, false);
    // Springs: none, in the plane (small: sticking), out of it, or long (sliding).
    const Vec3 spring = k % 4 == 0 ? Vec3{} : unit() * (k % 4 == 3 ? 1e-3 : 1e-6);
    s.nl.shear.push_back(spring);
    s.nl.neighbor.push_back(2 * k + 1);
    s.batch.add(k, 2 * k);
  }
  s.nl.reaction_force.resize(pairs);
  s.nl.reaction_torque.resize(pairs);
  s.nl.reaction_spin_resistance.resize(pairs);
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      InteractionCoefficients c;
      c.hertz.E_star = effectiveYoungsModulus(1e7 * (1 + a), 0.3, 1e8 * (1 + b), 0.25);
      c.hertz.G_star = effectiveShearModulus(1e7 * (1 + a), 0.3, 1e8 * (1 + b), 0.25);
      c.hertz.beta_t = dampingRatio(0.3 + 0.2 * a + 0.1 * b);
      c.hertz.beta = a == b ? c.hertz.beta_t : 1.2 * c.hertz.beta_t;
      if (a != b) c.hertz.min_normal = 0;  // the normal-force limit on the mixed pairs
      c.hertz.mu_s = 0.3 + 0.2 * b;
      c.mu_r = 0.05 + 0.1 * a;
      c.cohesion_energy_density = 1e5 * (1 + a + b);
      s.coefficients.push_back(c);
    }
  return s;
}

// The scalar law for slot k, as the pair pass evaluates it.
template <class Evaluator>
ContactOutput scalarContact(const PairScene& s, NeighborList& nl, int k) {
  const ParticleArrays& p = s.p;
  const std::int32_t i = s.batch.first[k], j = nl.neighbor[k];
  const Vec3 d = p.position[i] - p.position[j];
  const double rsum = p.radius[i] + p.radius[j];
  const double dist = std::sqrt(norm2(d));
  ContactInput in;
  in.n = d * (1.0 / dist);
  in.delta = rsum - dist;
  in.radius_i = p.radius[i];
  in.radius_j = p.radius[j];
  in.R_star = p.radius[i] * in.radius_j / rsum;
  in.m_star = 1.0 / (p.inv_mass[i] + p.inv_mass[j]);
  in.v_rel = p.velocity[i] - p.velocity[j];
  in.omega_i = p.omega[i];
  in.omega_j = p.omega[j];
  Vec3 unused;
  const InteractionCoefficients& c = s.coefficients[p.material[i] * 2 + p.material[j]];
  return Evaluator::evaluate(c, in, 1e-6, ContactHistory{&nl.shear[k], &unused});
}

template <class Evaluator>
void checkWidths(int pairs) {
  constexpr bool edem = Evaluator::resists_spin;
  constexpr bool linear = std::is_same_v<typename Evaluator::CohesionModel, CohesionLinear>;
  const PairScene scene = randomPairs(pairs);
  NeighborList expected = scene.nl;
  std::vector<ContactOutput> out;
  int sliding = 0, limited = 0;
  for (int k = 0; k < pairs; ++k) {
    const Vec3 before = expected.shear[k];
    out.push_back(scalarContact<Evaluator>(scene, expected, k));
    sliding += norm2(expected.shear[k] - before) > 1e-12;
    const bool mixed = scene.p.material[2 * k] != scene.p.material[2 * k + 1];
    limited += mixed && out.back().normal_force == 0.0;  // held at the limit (no cohesion)
  }
  REQUIRE(sliding > 0);
  if (!linear) REQUIRE(limited > 0);
  for (int width : availableBodyLaneWidths()) {
    PairScene s = scene;
    const PairKernelInput in{&s.p, &s.nl, s.coefficients.data(), 2, 1e-6, edem, linear};
    evaluatePairContacts(s.batch, in, width);
    int mismatches = 0;
    for (int k = 0; k < pairs; ++k) {
      const ContactOutput& o = out[k];
      const Vec3 force{s.batch.force[0][k], s.batch.force[1][k], s.batch.force[2][k]};
      const Vec3 torque{s.batch.torque[0][k], s.batch.torque[1][k], s.batch.torque[2][k]};
      bool same = sameBits(force, o.force_i) && sameBits(torque, o.torque_i) &&
                  sameBits(s.nl.shear[k], expected.shear[k]) &&
                  sameBits(s.nl.reaction_force[k], -o.force_i) &&
                  sameBits(s.nl.reaction_torque[k], o.torque_j);
      if (edem)
        same = same && sameBits(s.batch.spin[k], o.rolling_i) &&
               sameBits(s.nl.reaction_spin_resistance[k], o.rolling_j);
      if (!same) {
        ++mismatches;
        UNSCOPED_INFO("width " << width << ", contact " << k << ": force " << force.x << " vs "
                               << o.force_i.x);
      }
    }
    INFO("width " << width << ", " << pairs << " contacts, " << sliding << " sliding");
    CHECK(mismatches == 0);
  }
}

}  // namespace

TEST_CASE("pair contacts in lanes have the scalar law's bits at every width",
          "[sim][kernel][lanes]") {
  // 61 contacts: groups of 8 and 4, then the build's pack and one at a time.
  checkWidths<ContactEvaluator<RollingEdem, CohesionNone>>(61);
  checkWidths<ContactEvaluator<RollingEdem, CohesionLinear>>(61);
  checkWidths<ContactEvaluator<RollingNone, CohesionNone>>(37);
  checkWidths<ContactEvaluator<RollingNone, CohesionLinear>>(3);
}
