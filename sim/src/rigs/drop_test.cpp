#include "graintwin/sim/rigs/drop_test.h"

#include <algorithm>
#include <cmath>

#include "graintwin/sim/simulation.h"

namespace graintwin::sim::rigs {

namespace {

constexpr Vec3 kPlatePoint{0, 0, 0};
constexpr Vec3 kUp{0, 0, 1};
constexpr int kSeriesEvery = 10;  // steps between samples of the height and speed series

double gravity(const SimulationDef& def) {
  return norm(def.gravity);
}

// The impact's state machine over the steps after the first contact.
struct ImpactTracker {
  bool touching = false;
  bool rose = false;  // the centre of mass moved up since the last separation
  double bounding_radius = 0;
  DropMeasurement* out = nullptr;

  // Returns true once the impact has ended (see drop_test.h).
  bool update(const Simulation& s, bool now_touching) {
    const Vec3 v = particleVelocity(s);
    if (now_touching && !touching) ++out->contact_spells;
    if (!now_touching && touching) {
      out->rebound_speed = norm(v);
      out->vertical_restitution = v.z;  // divided by the impact's v_z at the end
      out->rebound_spin = norm(particleOmega(s));
      out->contact_duration = s.time() - out->impact_time;
      rose = false;
    }
    touching = now_touching;
    if (touching) return false;
    if (v.z > 0) rose = true;
    const bool clear = v.z > 0 && particlePosition(s).z > bounding_radius;
    const bool apex = rose && v.z <= 0;
    return clear || apex;
  }
};

void sample(const Simulation& s, DropMeasurement& m) {
  m.height.push(s.time(), particlePosition(s).z);
  m.speed.push(s.time(), norm(particleVelocity(s)));
}

}  // namespace

double plateRestitution(const DropRigDef& rig, const MaterialSet& m) {
  return rig.plate == SurfaceKind::particle ? m.particle_particle.restitution
                                            : m.particle_boundary.restitution;
}

SimulationDef dropDef(const DropRigDef& rig, const MaterialSet& m, double restitution) {
  SimulationDef def;
  addRigMaterials(def, m);
  singleParticleShapes(def, m);
  const size_t plate_interaction = rig.plate == SurfaceKind::particle ? 0 : 1;
  def.interactions[plate_interaction].restitution = restitution;
  WallDef plate;
  plate.name = "plate";
  plate.material = rig.plate == SurfaceKind::particle ? m.particle.name : m.boundary.name;
  plate.type = WallType::plane;
  plate.point = kPlatePoint;
  plate.normal = kUp;
  def.walls = {plate};
  def.seed = rig.run.seed;
  def.threads = rig.run.threads;
  def.snapshot_interval = rig.run.snapshot_interval;
  const double g = gravity(def);
  RigRunDef run = rig.run;
  run.expected_impact_speed = std::sqrt(2 * g * rig.height);
  def.expected_impact_speed = run.expected_impact_speed;
  const ParticleGeometry geo = particleGeometry(rig.particle, m, {});
  const double r_min = *std::min_element(geo.radius.begin(), geo.radius.end());
  const double wall_side = 2 * rig.height + 0.2;
  def.domain_min = {-wall_side, -wall_side, -geo.bounding_radius - 0.01};
  def.domain_max = {wall_side, wall_side, rig.height + 2 * geo.bounding_radius + 0.05};
  // Each member carries an equal share of the mass in the contact law (clump_dynamics.cpp).
  const double m_star = geo.mass / static_cast<double>(geo.radius.size());
  const MaterialDef& wall = rig.plate == SurfaceKind::particle ? m.particle : m.boundary;
  def.dt = rigTimeStep(run, m, wall, r_min, m_star, r_min);
  def.end_time = std::sqrt(2 * rig.height / g) + rig.rebound_time_limit;
  def.max_speed = std::max(def.max_speed, 4 * run.expected_impact_speed);
  return def;
}

DropMeasurement runDrop(const DropRigDef& rig, const MaterialSet& m, const Quaternion& q,
                        double restitution, std::unique_ptr<Simulation>* final_state) {
  auto s = std::make_unique<Simulation>(dropDef(rig, m, restitution));
  const double g = gravity(s->def());
  const double v0 = std::sqrt(2 * g * (rig.height - rig.start_gap));
  placeParticle(*s, rig.particle, m, q, kPlatePoint, kUp, rig.start_gap, {0, 0, -v0});
  DropMeasurement out;
  ImpactTracker tracker{false, false, particleGeometry(rig.particle, m, q).bounding_radius, &out};
  // The fall from start_gap takes at most start_gap / v0 (+ the gravity's gain): 2x is ample.
  const double contact_by = s->time() + 2 * rig.start_gap / std::max(v0, 1e-9) +
                            std::sqrt(2 * rig.start_gap / g) + 10 * s->dt();
  Vec3 v_before;
  bool contacted = false;
  sample(*s, out);
  while (true) {
    const Vec3 v_prev = particleVelocity(*s);
    s->step();
    if (s->stepCount() % kSeriesEvery == 0) sample(*s, out);
    const bool touching = touchesPlane(*s, kPlatePoint, kUp);
    if (!contacted) {
      if (touching) {
        contacted = true;
        v_before = v_prev;
        out.impact_time = s->time();
        tracker.touching = true;
        out.contact_spells = 1;
      } else if (s->time() > contact_by) {
        throw Error("drop test: the particle never reached the plate", GT_CODE_LOCATION);
      }
      continue;
    }
    if (tracker.update(*s, touching)) {
      out.complete = true;
      break;
    }
    if (s->time() - out.impact_time > rig.rebound_time_limit) break;
  }
  sample(*s, out);
  out.impact_speed = norm(v_before);
  out.speed_restitution = out.rebound_speed / out.impact_speed;
  out.vertical_restitution = v_before.z < 0 ? -out.vertical_restitution / v_before.z : 0;
  out.restitution = rig.vertical ? out.vertical_restitution : out.speed_restitution;
  out.steps = s->stepCount();
  if (final_state) *final_state = std::move(s);
  return out;
}

DropSeries runDrops(const DropRigDef& rig, const MaterialSet& m, double restitution,
                    std::unique_ptr<Simulation>* last_state) {
  DropSeries out;
  out.input_restitution = restitution;
  double sum = 0, sum2 = 0;
  for (size_t k = 0; k < rig.orientations.size(); ++k) {
    out.drops.push_back(runDrop(rig, m, rig.orientations[k], restitution, last_state));
    const DropMeasurement& d = out.drops.back();
    if (!d.complete)
      out.warnings.push_back("orientation " + std::to_string(k + 1) +
                             ": the impact had not ended at drop.rebound_time_limit_s (a particle "
                             "still in contact: restitution from its last separation)");
    sum += d.restitution;
    sum2 += d.restitution * d.restitution;
  }
  const double n = static_cast<double>(out.drops.size());
  out.restitution = sum / n;
  out.restitution_std = n > 1 ? std::sqrt(std::max(0.0, (sum2 - sum * sum / n) / (n - 1))) : 0;
  return out;
}

}  // namespace graintwin::sim::rigs
