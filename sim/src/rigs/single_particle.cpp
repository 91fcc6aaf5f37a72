#include "graintwin/sim/rigs/single_particle.h"

#include <algorithm>
#include <numbers>

namespace graintwin::sim::rigs {

namespace {

constexpr double kMm = 1e-3;

ClumpShapeProperties shapeAt(const MaterialSet& m, int shape, double radius) {
  const ClumpShapeProperties p = computeShapeProperties(m.defined_shapes[shape].shape, 60);
  return scaled(p, radius / p.equivalent_radius);
}

}  // namespace

ParticlePickDef readParticlePick(const ConfigTable& t, bool rotation_lock_key, bool lock_default) {
  ParticlePickDef p;
  p.shape = t.string("shape", "sphere");
  p.shape_at = t.locate("shape");
  p.radius = 0.5 * t.number("diameter_mm", 0.0, Range::nonNegative()) * kMm;
  if (rotation_lock_key) p.lock_rotation = t.boolean("lock_rotation", lock_default);
  return p;
}

int pickedShape(const ParticlePickDef& pick, const MaterialSet& m) {
  if (pick.shape == "sphere") return -1;
  std::string names;
  for (size_t k = 0; k < m.defined_shapes.size(); ++k) {
    if (m.defined_shapes[k].shape.name == pick.shape) return static_cast<int>(k);
    names += (k ? ", " : "") + m.defined_shapes[k].shape.name;
  }
  GT_INPUT_ERROR(pick.shape_at, "the material (" + m.source + ") has no shape '" + pick.shape +
                                    "'; its shapes: " + (names.empty() ? "none" : names) +
                                    ", or \"sphere\"");
}

double pickedRadius(const ParticlePickDef& pick, const MaterialSet& m) {
  return pick.radius > 0 ? pick.radius : meanRadius(m.size);
}

ParticleGeometry particleGeometry(const ParticlePickDef& pick, const MaterialSet& m,
                                  const Quaternion& q) {
  ParticleGeometry g;
  const double r = pickedRadius(pick, m);
  const int shape = pickedShape(pick, m);
  const double rho = m.particle.density;
  if (shape < 0) {
    g.offset = {{}};
    g.radius = {r};
    g.mass = rho * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    g.bounding_radius = r;
    return g;
  }
  const ClumpShapeProperties p = shapeAt(m, shape, r);
  // The shape's principal frame -> its own frame -> the world.
  const Quaternion to_world = q * p.principal_axes;
  for (size_t k = 0; k < p.member_offsets.size(); ++k) {
    g.offset.push_back(to_world.rotate(p.member_offsets[k]));
    g.radius.push_back(p.member_radii[k]);
  }
  g.mass = rho * p.volume;
  g.bounding_radius = p.bounding_radius;
  return g;
}

void placeParticle(Simulation& sim, const ParticlePickDef& pick, const MaterialSet& m,
                   const Quaternion& q, const Vec3& point, const Vec3& normal, double gap,
                   const Vec3& velocity) {
  const ParticleGeometry g = particleGeometry(pick, m, q);
  double lowest = 0;  // extreme member point along -normal, relative to the centre of mass
  for (size_t k = 0; k < g.offset.size(); ++k)
    lowest = std::min(lowest, dot(g.offset[k], normal) - g.radius[k]);
  const Vec3 x = point + (gap - lowest) * normal;
  const int shape = pickedShape(pick, m);
  std::int64_t id = 0;
  if (shape < 0) {
    ParticleArrays& p = sim.mutableParticles();
    p.add(id, x, velocity, {}, g.radius[0], m.particle.density, 0, false);
    if (pick.lock_rotation) {
      p.inv_inertia.back() = 0;
      p.inv_rolling_inertia.back() = 0;
    }
  } else {
    const ClumpShapeProperties& base = sim.shapeProperties()[shape];
    const double factor = pickedRadius(pick, m) / base.equivalent_radius;
    sim.addClump(shape, factor, 0, x, q * base.principal_axes, velocity, {}, id);
  }
  sim.particlesChanged();
}

void singleParticleShapes(SimulationDef& def, const MaterialSet& m) {
  def.shapes.clear();
  for (const ShapeShare& s : m.defined_shapes) def.shapes.push_back(s.shape);
}

Vec3 particlePosition(const Simulation& sim) {
  return sim.bodies().size() > 0 ? sim.bodies().position[0] : sim.particles().position[0];
}

Vec3 particleVelocity(const Simulation& sim) {
  return sim.bodies().size() > 0 ? sim.bodies().velocity[0] : sim.particles().velocity[0];
}

Vec3 particleOmega(const Simulation& sim) {
  return sim.bodies().size() > 0 ? sim.bodies().omega[0] : sim.particles().omega[0];
}

bool touchesPlane(const Simulation& sim, const Vec3& point, const Vec3& normal) {
  const ParticleArrays& p = sim.particles();
  for (size_t i = 0; i < p.size(); ++i)
    if (dot(p.position[i] - point, normal) < p.radius[i]) return true;
  return false;
}

}  // namespace graintwin::sim::rigs
