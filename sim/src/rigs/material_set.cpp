#include "graintwin/sim/rigs/material_set.h"

#include <cmath>
#include <numbers>

#include "graintwin/sim/scene_config.h"

namespace graintwin::sim::rigs {

namespace {

InteractionDef readContact(const ConfigTable& t, const std::string& a, const std::string& b) {
  InteractionDef i;
  i.material_a = a;
  i.material_b = b;
  i.static_friction = t.number("static_friction", Range::nonNegative());
  i.rolling_friction = t.number("rolling_friction", 0.0, Range::nonNegative());
  i.restitution = t.number("restitution", Range::leftOpen(0, 1));
  i.rolling_damping = t.number("rolling_damping", 0.3, Range::closed(0, 1));
  i.limit_normal_force = t.boolean("limit_normal_force", false);
  i.cohesion_energy_density = t.number("cohesion_energy_density_j_m3", 0.0, Range::nonNegative());
  // Capillary bridges (cohesion_model = "capillary"), the scene files' keys.
  i.surface_tension = t.number("surface_tension_n_m", i.surface_tension, Range::nonNegative());
  i.contact_angle = t.number("contact_angle_deg", 0.0, Range::rightOpen(0, 90)) * M_PI / 180.0;
  i.bridge_volume = t.number("bridge_volume_m3", 0.0, Range::nonNegative());
  i.moisture_content = t.number("moisture_content_wb", 0.0, Range::rightOpen(0, 1));
  return i;
}

SizeDistributionDef scaledSize(SizeDistributionDef d, double f) {
  d.radius *= f;
  for (double& r : d.radii) r *= f;
  d.min_radius *= f;
  d.max_radius *= f;
  d.median_radius *= f;
  d.mean_radius *= f;
  d.std_radius *= f;
  return d;
}

std::vector<ShapeShare> readShapes(const ConfigTable& particles) {
  std::vector<ShapeShare> shapes;
  for (const ConfigTable& t : particles.tables("shape")) {
    ShapeShare s;
    s.shape = readClumpShape(t.table("clump"));
    s.fraction = t.number("fraction", Range::positive());
    shapes.push_back(s);
  }
  return shapes;
}

void readParticles(const ConfigTable& t, MaterialSet& m) {
  m.size_scale = t.number("size_scale", 1.0, Range::positive());
  m.size = scaledSize(readSizeDistribution(t.table("size")), m.size_scale);
  const std::string kind = t.choice("kind", "spheres", {"spheres", "clumps"});
  m.defined_shapes = readShapes(t);  // unused by filled rigs of spheres
  if (kind == "clumps") {
    m.shapes = m.defined_shapes;
    if (m.shapes.empty())
      t.fail("kind", "kind = \"clumps\" needs at least one [[particles.shape]]");
  }
}

}  // namespace

MaterialSet readMaterialSet(const ConfigTable& root) {
  MaterialSet m;
  m.source = root.file();
  const ConfigTable mat = root.table("material");
  m.particle.name = mat.string("name");
  m.particle.density = mat.number("density_kg_m3", Range::positive());
  m.particle.poisson_ratio = mat.number("poisson_ratio", 0.35, Range::open(-1, 0.5));
  m.reference_youngs_modulus = mat.number("youngs_modulus_pa", Range::positive());
  m.particle.youngs_modulus =
      mat.number("simulation_youngs_modulus_pa", m.reference_youngs_modulus, Range::positive());
  m.loose_bulk_density = mat.number("loose_bulk_density_kg_m3", Range::positive());
  if (m.loose_bulk_density >= m.particle.density)
    mat.fail("loose_bulk_density_kg_m3", "must be below density_kg_m3 (a bulk has voids)");
  m.fill_bulk_density =
      mat.number("fill_bulk_density_kg_m3", m.loose_bulk_density, Range::positive());
  if (m.fill_bulk_density >= m.particle.density)
    mat.fail("fill_bulk_density_kg_m3", "must be below density_kg_m3 (a bulk has voids)");
  const ConfigTable models = root.table("contact_models");
  m.rolling_model = *rollingModelFromName(
      models.choice("rolling_model", "edem", {"edem", "cdt", "epsd", "none"}));
  m.cohesion_model =
      *cohesionModelFromName(models.choice("cohesion_model", "none", {"none", "linear", "capillary"}));
  const ConfigTable wall = root.table("boundary");
  m.boundary.name = wall.string("name");
  if (m.boundary.name == m.particle.name) wall.fail("name", "must differ from material.name");
  m.boundary.density = wall.number("density_kg_m3", Range::positive());
  m.boundary.poisson_ratio = wall.number("poisson_ratio", 0.35, Range::open(-1, 0.5));
  m.boundary.youngs_modulus =
      wall.number("simulation_youngs_modulus_pa", m.particle.youngs_modulus, Range::positive());
  m.particle_particle =
      readContact(root.table("particle_particle"), m.particle.name, m.particle.name);
  m.particle_boundary =
      readContact(root.table("particle_boundary"), m.particle.name, m.boundary.name);
  readParticles(root.table("particles"), m);
  return m;
}

double effectiveCohesion(double c, const MaterialSet& m) {
  return c * std::pow(m.particle.youngs_modulus / m.reference_youngs_modulus, 2.0 / 3.0);
}

double meanRadius(const SizeDistributionDef& d) {
  using Kind = SizeDistributionDef::Kind;
  switch (d.kind) {
    case Kind::constant:
      return d.radius;
    case Kind::uniform:
      return 0.5 * (d.min_radius + d.max_radius);
    case Kind::lognormal:
      return d.median_radius;
    case Kind::normal:
      return d.mean_radius;
    case Kind::discrete: {
      double sum = 0, weight = 0;
      for (size_t k = 0; k < d.radii.size(); ++k) {
        sum += d.radii[k] * d.fractions[k];
        weight += d.fractions[k];
      }
      return weight > 0 ? sum / weight : 0;
    }
  }
  return d.radius;
}

double meanVolume(const SizeDistributionDef& d) {
  Random random(12345);
  const std::vector<double> radii = sampleRadii(d, 2000, random);
  double v = 0;
  for (double r : radii) v += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  return v / static_cast<double>(radii.size());
}

}  // namespace graintwin::sim::rigs
