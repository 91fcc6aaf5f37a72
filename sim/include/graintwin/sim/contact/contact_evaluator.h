// The composed contact law: Hertz-Mindlin normal and tangential force plus one rolling
// resistance model, evaluated per contact with no virtual call (the pair loop is a template
// over the evaluator, after HOOMD-blue's PotentialPair<Evaluator>).
#pragma once

#include "graintwin/sim/contact/capillary_willett.h"
#include "graintwin/sim/contact/cohesion_linear.h"
#include "graintwin/sim/contact/hertz_mindlin.h"
#include "graintwin/sim/contact/rolling_cdt.h"
#include "graintwin/sim/contact/rolling_edem.h"
#include "graintwin/sim/contact/rolling_epsd.h"

namespace graintwin::sim {

// Coefficients of one interaction pair (material i with material j, or with a wall material).
struct InteractionCoefficients {
  HertzMindlinCoefficients hertz;  // E*, G*, beta, mu_s
  double mu_r = 0;                 // -, rolling friction coefficient
  double rolling_damping = 0;      // -, EPSD viscous damping ratio eta_r
  double cohesion_energy_density = 0;  // J/m^3, linear cohesion C_e
  double surface_tension = 0;      // N/m, capillary bridge gamma
  double contact_angle = 0;        // rad, capillary bridge theta
  double bridge_volume = 0;        // m^3, fixed volume per bridge; 0: from moisture
  double bridge_liquid_ratio = 0;  // -, bridge volume per solid volume of the two particles
};

// Geometry and kinematics of one contact, seen from particle i.
struct ContactInput {
  Vec3 n;              // -, unit normal from j (or the wall) to i
  double delta = 0;    // m, normal overlap (> 0)
  double radius_i = 0; // m, radius of sphere i
  double radius_j = 0; // m, radius of sphere j; 0 for a wall
  double R_star = 0;   // m, effective radius (R_i for a wall)
  double m_star = 0;   // kg, effective mass (m_i for a wall)
  double I_r = 0;      // kg m^2, equivalent rolling inertia (EPSD only)
  Vec3 v_rel;          // m/s, v_i - v_j, or v_i minus the wall's velocity at the contact point
  Vec3 omega_i;        // rad/s
  Vec3 omega_j;        // rad/s, of j or of the wall
  double gap = 0;      // m, surface separation (capillary only; -delta when overlapping)
  double bridge_volume = 0;  // m^3, capillary bridge volume of this pair
};

struct ContactOutput {
  Vec3 force_i;   // N, on i (j receives -force_i)
  Vec3 torque_i;  // N m, on i about its centre
  Vec3 torque_j;  // N m, on j about its centre (unused for walls)
  double normal_force = 0;  // N, signed normal force (positive repulsive)
  // EDEM rolling: magnitudes of the torques resisting each particle's own spin [N m],
  // applied by the integrator (see rolling_edem.h). Zero for the other models.
  double rolling_i = 0;
  double rolling_j = 0;
};

// Per-contact history: the tangential spring [m] and, for EPSD, the rolling spring [N m].
struct ContactHistory {
  Vec3* shear = nullptr;
  Vec3* rolling = nullptr;
};

template <class Rolling, class Cohesion = CohesionNone>
struct ContactEvaluator {
  using RollingModel = Rolling;
  using CohesionModel = Cohesion;
  static constexpr bool rolling_history = Rolling::has_history;
  static constexpr bool resists_spin = std::is_same_v<Rolling, RollingEdem>;
  static constexpr bool capillary = std::is_same_v<Cohesion, CapillaryWillett>;

  // Radius in the cohesion laws: 2 R* between particles, the particle's radius at a wall.
  static double cohesionRadius(const ContactInput& in) {
    return in.radius_j > 0 ? 2.0 * in.R_star : in.radius_i;
  }

  // Attractive normal force [N] of the cohesion model while the surfaces overlap.
  static double cohesionForce(const InteractionCoefficients& c, const ContactInput& in) {
    if constexpr (std::is_same_v<Cohesion, CohesionLinear>) {
      return linearCohesionForce(c.cohesion_energy_density, cohesionRadius(in), in.delta);
    } else if constexpr (capillary) {
      const double radius = in.radius_j > 0 ? 2.0 * in.R_star : 2.0 * in.radius_i;
      return capillaryBridgeForce(c.surface_tension, c.contact_angle, radius, in.bridge_volume, 0.0);
    }
    return 0.0;
  }

  // A capillary bridge across a gap (no contact): attractive force along n, no friction.
  static ContactOutput evaluateBridge(const InteractionCoefficients& c, const ContactInput& in) {
    const double radius = in.radius_j > 0 ? 2.0 * in.R_star : 2.0 * in.radius_i;
    const double f = capillaryBridgeForce(c.surface_tension, c.contact_angle, radius, in.bridge_volume, in.gap);
    ContactOutput out;
    out.normal_force = -f;
    out.force_i = -f * in.n;
    return out;
  }

  static ContactOutput evaluate(const InteractionCoefficients& c, const ContactInput& in, double dt,
                                const ContactHistory& history) {
    // Levers from each centre to the contact point.
    const double arm_i = in.radius_i - 0.5 * in.delta;
    const double arm_j = in.radius_j > 0 ? in.radius_j - 0.5 * in.delta : 0.0;
    const Vec3 v_contact = in.v_rel - cross(arm_i * in.omega_i + arm_j * in.omega_j, in.n);
    // Cohesion pulls the surfaces together and, as a normal load, raises the friction limit.
    const double attraction = cohesionForce(c, in);
    const HertzMindlinForce hm = hertzMindlin(c.hertz, in.delta, in.n, v_contact, in.R_star,
                                              in.m_star, dt, *history.shear, attraction);

    ContactOutput out;
    out.normal_force = hm.normal - attraction;
    out.force_i = out.normal_force * in.n + hm.tangential;
    const Vec3 n_cross_ft = cross(in.n, hm.tangential);
    out.torque_i = -arm_i * n_cross_ft;
    out.torque_j = -arm_j * n_cross_ft;

    if constexpr (std::is_same_v<Rolling, RollingEdem>) {
      out.rolling_i = rollingResistanceEdem(c.mu_r, hm.normal, arm_i);
      out.rolling_j = rollingResistanceEdem(c.mu_r, hm.normal, arm_j);
    } else if constexpr (std::is_same_v<Rolling, RollingCdt>) {
      const Vec3 m = rollingTorqueCdt(c.mu_r, hm.elastic, in.R_star, in.omega_i - in.omega_j);
      out.torque_i += m;
      out.torque_j -= m;
    } else if constexpr (std::is_same_v<Rolling, RollingEpsd>) {
      const RollingEpsdInput r{c.mu_r, c.rolling_damping, hm.normal, hm.elastic / in.delta,
                               in.R_star, in.I_r, dt};
      const Vec3 m = rollingTorqueEpsd(r, in.n, in.omega_i - in.omega_j, *history.rolling);
      out.torque_i += m;
      out.torque_j -= m;
    }
    return out;
  }
};

}  // namespace graintwin::sim
