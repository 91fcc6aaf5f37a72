// Elastic Hertz normal impact (CoR 1, gravity off), sphere-plane and sphere-sphere, two
// material sets: the largest overlap and the contact duration against the analytic Hertz
// result delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), t_c = 2.9432 delta_max / v, within 1 %.
#include <catch2/catch.hpp>

#include "impact_util.h"

using namespace gt_test;

namespace {

void checkHertz(const ImpactSetup& s) {
  const PairEffective pe = effective(s);
  const double delta = hertzMaxOverlap(pe, s.normal_speed);
  const double tc = hertzDuration(pe, s.normal_speed);
  const ImpactResult r = runImpact(s);
  INFO("material " << s.sphere_material.name << " on " << s.other_material.name << ", R " << s.radius
                   << " m, other R " << s.other_radius << " m, v " << s.normal_speed << " m/s");
  INFO("delta_max measured " << r.delta_max << " m, analytic " << delta << " m; t_c measured "
                             << r.duration << " s, analytic " << tc << " s; " << r.contact_steps
                             << " steps in contact");
  GT_REPORT("Hertz " << (s.other_radius > 0 ? "sphere-sphere " : "sphere-plane ") << s.sphere_material.name
                     << "/" << s.other_material.name << " v " << s.normal_speed << ": delta_max " << r.delta_max
                     << " vs " << delta << " (" << 100 * (r.delta_max / delta - 1) << " %), t_c " << r.duration
                     << " vs " << tc << " (" << 100 * (r.duration / tc - 1) << " %), " << r.contact_steps
                     << " steps");
  CHECK(r.contact_steps >= 100);
  CHECK(relErr(r.delta_max, delta) < 0.01);
  CHECK(relErr(r.duration, tc) < 0.01);
  // Elastic: the separation speed equals the approach speed.
  CHECK(relErr(r.rebound_normal, s.normal_speed) < 0.01);
}

}  // namespace

TEST_CASE("Hertz elastic impact, sphere-plane", "[sim][verify][hertz]") {
  for (double v : {0.1, 1.0, 3.0}) {
    ImpactSetup s;
    s.normal_speed = v;
    s.steps_per_contact = 300;
    s.sphere_material = s.other_material = softMaterial();
    checkHertz(s);
    s.sphere_material = s.other_material = glassMaterial();
    checkHertz(s);
  }
  // A glass sphere on a soft plane: E* from the two materials.
  ImpactSetup mixed;
  mixed.sphere_material = glassMaterial();
  mixed.other_material = softMaterial();
  mixed.radius = 4e-3;
  mixed.steps_per_contact = 300;
  checkHertz(mixed);
}

TEST_CASE("Hertz elastic impact, sphere-sphere", "[sim][verify][hertz]") {
  for (double v : {0.1, 1.0, 3.0}) {
    ImpactSetup s;
    s.normal_speed = v;
    s.other_radius = s.radius;
    s.steps_per_contact = 300;
    s.sphere_material = s.other_material = softMaterial();
    checkHertz(s);
    s.sphere_material = s.other_material = glassMaterial();
    checkHertz(s);
  }
  // Unequal spheres of different materials: R*, m* and E* of the pair.
  ImpactSetup mixed;
  mixed.sphere_material = softMaterial();
  mixed.other_material = glassMaterial();
  mixed.radius = 2.5e-3;
  mixed.other_radius = 4e-3;
  mixed.steps_per_contact = 300;
  checkHertz(mixed);
}

TEST_CASE("the Hertz comparison can fail: a wrong modulus is detected", "[sim][verify][hertz]") {
  // The analytic value for E doubled differs by 2^(-2/5) - 1 = -24 % in delta_max: the
  // measurement distinguishes it, so the 1 % checks above are not vacuous.
  ImpactSetup s;
  s.steps_per_contact = 300;
  const ImpactResult r = runImpact(s);
  PairEffective wrong = effective(s);
  wrong.E_star *= 2;
  CHECK(relErr(r.delta_max, hertzMaxOverlap(wrong, s.normal_speed)) > 0.2);
}
