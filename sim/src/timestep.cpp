#include "graintwin/sim/timestep.h"

#include <cmath>
#include <numbers>

namespace graintwin::sim {

double rayleighTime(double radius, double density, double E, double nu) {
  const double G = E / (2 * (1 + nu));
  return std::numbers::pi * radius * std::sqrt(density / G) / (0.1631 * nu + 0.8766);
}

double hertzCollisionTime(double m_star, double R_star, double E_star, double v) {
  return 2.87 * std::pow(m_star * m_star / (R_star * E_star * E_star * v), 0.2);
}

}  // namespace graintwin::sim
