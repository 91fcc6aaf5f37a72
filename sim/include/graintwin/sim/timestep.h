// Time-step guidance from the Rayleigh time and the Hertz collision time (physics.md).
#pragma once

#include <string>
#include <vector>

namespace graintwin::sim {

// T_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766) [s], G = E / (2 (1 + nu)).
double rayleighTime(double radius, double density, double youngs_modulus, double poisson_ratio);

// Hertz collision duration t_c = 2.87 (m*^2 / (R* E*^2 v))^0.2 [s] at impact speed v [m/s].
double hertzCollisionTime(double m_star, double R_star, double E_star, double impact_speed);

struct TimeStepAdvice {
  double rayleigh_time = 0;    // s, smallest over the particle materials and sizes
  double collision_time = 0;   // s, shortest Hertz contact at the expected impact speed
  double suggested_dt = 0;     // s, min(0.2 T_R, t_c / 50)
  bool unsafe = false;         // dt above the Rayleigh time or under 10 steps per collision
  std::vector<std::string> warnings;  // dt above 30 % of T_R, fewer than 20 steps per collision
};

}  // namespace graintwin::sim
