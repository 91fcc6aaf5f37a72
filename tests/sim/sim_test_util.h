// Helpers shared by the sim verification tests: definitions built directly in C++, lookups
// by stable particle id, and a least-squares line fit.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "graintwin/sim/simulation.h"

// Prints "[verify] <what>" when GRAINTWIN_TEST_REPORT is set: the measured and analytic values
// of the verification tests, for reports.
#define GT_REPORT(what)                                                         \
  do {                                                                          \
    if (std::getenv("GRAINTWIN_TEST_REPORT")) std::cout << "[verify] " << what << std::endl; \
  } while (0)

namespace gt_test {

using namespace graintwin;
using namespace graintwin::sim;

inline MaterialDef material(const std::string& name, double E, double nu, double rho) {
  MaterialDef m;
  m.name = name;
  m.youngs_modulus = E;
  m.poisson_ratio = nu;
  m.density = rho;
  return m;
}

// The two material sets of the verification tests: a reduced-modulus coal-like material and glass.
inline MaterialDef softMaterial() { return material("soft", 1e7, 0.35, 1430); }
inline MaterialDef glassMaterial() { return material("glass", 7e10, 0.22, 2500); }

inline InteractionDef interaction(const std::string& a, const std::string& b, double mu_s, double mu_r,
                                  double restitution) {
  InteractionDef i;
  i.material_a = a;
  i.material_b = b;
  i.static_friction = mu_s;
  i.rolling_friction = mu_r;
  i.restitution = restitution;
  return i;
}

inline SphereDef sphere(const std::string& mat, Vec3 x, double r, Vec3 v = {}, Vec3 w = {},
                        bool frozen = false) {
  SphereDef s;
  s.material = mat;
  s.position = x;
  s.radius = r;
  s.velocity = v;
  s.angular_velocity = w;
  s.frozen = frozen;
  return s;
}

inline WallDef plane(const std::string& name, const std::string& mat, Vec3 point, Vec3 normal) {
  WallDef w;
  w.name = name;
  w.material = mat;
  w.type = WallType::plane;
  w.point = point;
  w.normal = normal;
  return w;
}

// A single-threaded, gravity-free definition with time step dt [s].
inline SimulationDef baseDef(double dt) {
  SimulationDef d;
  d.dt = dt;
  d.end_time = 1;
  d.gravity = {0, 0, 0};
  d.threads = 1;
  return d;
}

inline double sphereMass(double rho, double r) { return rho * 4.0 / 3.0 * std::numbers::pi * r * r * r; }

// Index of the particle with stable id `id` (particles are reordered by the neighbour list).
inline size_t indexOf(const Simulation& s, std::int64_t id) {
  const auto& ids = s.particles().id;
  for (size_t k = 0; k < ids.size(); ++k)
    if (ids[k] == id) return k;
  throw std::runtime_error("no particle with id " + std::to_string(id));
}

struct LineFit {
  double slope = 0, intercept = 0;
};

inline LineFit fitLine(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t k = 0; k < x.size(); ++k) {
    sx += x[k];
    sy += y[k];
    sxx += x[k] * x[k];
    sxy += x[k] * y[k];
  }
  LineFit f;
  f.slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  f.intercept = (sy - f.slope * sx) / n;
  return f;
}

// Relative difference |a - b| / |b|.
inline double relErr(double a, double b) { return std::abs(a - b) / std::abs(b); }

}  // namespace gt_test
