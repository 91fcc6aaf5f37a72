// Restitution of a normal impact: rebound/impact speed ratio within 1 % of the input CoR, for
// CoR 0.1 to 0.95 at 0.1, 1 and 5 m/s, sphere-plane and sphere-sphere, gravity off.
//
// With the Hertz-Mindlin damping of physics.md (-2 sqrt(5/6) beta sqrt(S_n m*) v_n, S_n ~ delta^1/2)
// the equation of motion scales so that the restitution is independent of the impact speed and
// equals e exactly in the continuum (the contact ends when the overlap returns to zero; the
// damping makes the force slightly tensile at the end). The time discretisation adds an error of
// about 1.5 % at CoR 0.1 with 50 steps per contact and 0.7 % with 100, so dt is chosen for
// >= 150 steps per contact (300 here).
#include <catch2/catch.hpp>

#include "impact_util.h"

using namespace gt_test;

namespace {

void checkRestitution(ImpactSetup s, double e, double v) {
  s.restitution = e;
  s.normal_speed = v;
  s.steps_per_contact = 300;
  const ImpactResult r = runImpact(s);
  const double ratio = r.rebound_normal / v;
  INFO((s.other_radius > 0 ? "sphere-sphere" : "sphere-plane") << ", " << s.sphere_material.name << ", CoR "
                                                               << e << ", v " << v << " m/s: ratio " << ratio
                                                               << ", " << r.contact_steps << " steps in contact");
  GT_REPORT("restitution " << (s.other_radius > 0 ? "sphere-sphere " : "sphere-plane ") << s.sphere_material.name
                           << "/" << s.other_material.name << " e " << e << " v " << v << ": ratio " << ratio
                           << " (" << 100 * (ratio / e - 1) << " %), " << r.contact_steps << " steps");
  CHECK(r.contact_steps >= 150);
  CHECK(relErr(ratio, e) < 0.01);
}

}  // namespace

TEST_CASE("restitution equals the input CoR, sphere-plane", "[sim][verify][restitution]") {
  for (double e : {0.1, 0.3, 0.55, 0.78, 0.95})
    for (double v : {0.1, 1.0, 5.0}) {
      ImpactSetup s;
      checkRestitution(s, e, v);
    }
  // Glass at 1 m/s.
  ImpactSetup g;
  g.sphere_material = g.other_material = glassMaterial();
  for (double e : {0.1, 0.55, 0.95}) checkRestitution(g, e, 1.0);
}

TEST_CASE("restitution equals the input CoR, sphere-sphere", "[sim][verify][restitution]") {
  for (double e : {0.1, 0.3, 0.55, 0.78, 0.95})
    for (double v : {0.1, 1.0, 5.0}) {
      ImpactSetup s;
      s.other_radius = s.radius;
      checkRestitution(s, e, v);
    }
  // Unequal spheres, different materials.
  ImpactSetup m;
  m.other_material = glassMaterial();
  m.other_radius = 4e-3;
  for (double e : {0.1, 0.55, 0.95}) checkRestitution(m, e, 1.0);
}
