#include "graintwin/sim/rigs/drop_test.h"

#include <algorithm>
#include <cmath>

#include "graintwin/sim/run_driver.h"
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

namespace {

// What a drop keeps between its steps (the run driver's rig state): the series' drops so far,
// the current drop's measurement and its impact tracker.
struct DropRunState {
  std::uint64_t orientation = 0;  // index of the drop under way
  std::vector<DropMeasurement> done;
  DropMeasurement current;
  ImpactTracker tracker;
  Vec3 v_before, v_prev;  // m/s, at the step before the first contact; before the last step
  bool contacted = false;
  double contact_by = 0;  // s, the latest first contact

  void save(StateBytesWriter& w) const {
    w.pod(orientation);
    w.pod<std::uint64_t>(done.size());
    for (const DropMeasurement& d : done) saveMeasurement(w, d);
    saveMeasurement(w, current);
    w.pod<std::uint8_t>(tracker.touching);
    w.pod<std::uint8_t>(tracker.rose);
    w.pod(tracker.bounding_radius);
    w.pod(v_before);
    w.pod(v_prev);
    w.pod<std::uint8_t>(contacted);
    w.pod(contact_by);
  }
  void load(StateBytesReader& r) {
    std::uint64_t n = 0;
    r.pod(orientation);
    r.pod(n);
    done.assign(n, {});
    for (DropMeasurement& d : done) loadMeasurement(r, d);
    loadMeasurement(r, current);
    std::uint8_t touching = 0, rose = 0, contact = 0;
    r.pod(touching);
    r.pod(rose);
    r.pod(tracker.bounding_radius);
    r.pod(v_before);
    r.pod(v_prev);
    r.pod(contact);
    r.pod(contact_by);
    tracker.touching = touching != 0;
    tracker.rose = rose != 0;
    contacted = contact != 0;
  }

 private:
  static void saveMeasurement(StateBytesWriter& w, const DropMeasurement& d) {
    for (double v : {d.impact_speed, d.rebound_speed, d.restitution, d.speed_restitution,
                     d.vertical_restitution, d.rebound_spin, d.impact_time, d.contact_duration})
      w.pod(v);
    w.pod<std::int64_t>(d.contact_spells);
    w.pod<std::uint8_t>(d.complete);
    w.pod(d.steps);
    for (const TimeSeries* t : {&d.height, &d.speed}) {
      w.vec(t->time);
      w.vec(t->value);
    }
  }
  static void loadMeasurement(StateBytesReader& r, DropMeasurement& d) {
    for (double* v :
         {&d.impact_speed, &d.rebound_speed, &d.restitution, &d.speed_restitution,
          &d.vertical_restitution, &d.rebound_spin, &d.impact_time, &d.contact_duration})
      r.pod(*v);
    std::int64_t spells = 0;
    std::uint8_t complete = 0;
    r.pod(spells);
    r.pod(complete);
    r.pod(d.steps);
    d.contact_spells = static_cast<int>(spells);
    d.complete = complete != 0;
    for (TimeSeries* t : {&d.height, &d.speed}) {
      r.vec(t->time);
      r.vec(t->value);
    }
  }
};

// A fresh drop in orientation `q`: the particle placed start_gap above the plate at the
// free-fall speed, the state reset for it.
std::unique_ptr<Simulation> startDrop(const DropRigDef& rig, const MaterialSet& m,
                                      const Quaternion& q, double restitution, DropRunState& st) {
  auto s = std::make_unique<Simulation>(dropDef(rig, m, restitution));
  const double g = gravity(s->def());
  const double v0 = std::sqrt(2 * g * (rig.height - rig.start_gap));
  placeParticle(*s, rig.particle, m, q, kPlatePoint, kUp, rig.start_gap, {0, 0, -v0});
  st.current = DropMeasurement{};
  st.tracker =
      ImpactTracker{false, false, particleGeometry(rig.particle, m, q).bounding_radius, nullptr};
  st.contacted = false;
  st.v_before = {};
  st.v_prev = particleVelocity(*s);
  // The fall from start_gap takes at most start_gap / v0 (+ the gravity's gain): 2x is ample.
  st.contact_by = s->time() + 2 * rig.start_gap / std::max(v0, 1e-9) +
                  std::sqrt(2 * rig.start_gap / g) + 10 * s->dt();
  sample(*s, st.current);
  return s;
}

// After each step: the series sample, and the velocity the next step starts from.
void afterStep(const Simulation& s, DropRunState& st) {
  if (s.stepCount() % kSeriesEvery == 0) sample(s, st.current);
}

// "fall": to the first contact (an error when it never comes).
RunPhase fallPhase(DropRunState& st) {
  RunPhase p;
  p.name = "fall";
  p.end_time = [&st](const Simulation& s) { return st.contact_by + s.dt(); };
  p.done = [&st](Simulation& s) {
    afterStep(s, st);
    if (touchesPlane(s, kPlatePoint, kUp)) {
      st.contacted = true;
      st.v_before = st.v_prev;
      st.current.impact_time = s.time();
      st.tracker.touching = true;
      st.current.contact_spells = 1;
      return true;
    }
    st.v_prev = particleVelocity(s);
    return false;
  };
  p.finish = [&st](Simulation&) {
    if (!st.contacted)
      throw Error("drop test: the particle never reached the plate", GT_CODE_LOCATION);
  };
  return p;
}

// "impact": from the first contact until the impact has ended (drop_test.h) or the time limit.
RunPhase impactPhase(const DropRigDef& rig, DropRunState& st) {
  RunPhase p;
  p.name = "impact";
  p.end_time = [&st, &rig](const Simulation&) {
    return st.current.impact_time + rig.rebound_time_limit;
  };
  p.done = [&st](Simulation& s) {
    afterStep(s, st);
    st.tracker.out = &st.current;
    if (!st.tracker.update(s, touchesPlane(s, kPlatePoint, kUp))) return false;
    st.current.complete = true;
    return true;
  };
  return p;
}

// The measurement of the finished drop in `s`.
DropMeasurement finishDrop(const DropRigDef& rig, const Simulation& s, DropRunState& st) {
  DropMeasurement out = std::move(st.current);
  sample(s, out);
  out.impact_speed = norm(st.v_before);
  out.speed_restitution = out.rebound_speed / out.impact_speed;
  out.vertical_restitution = st.v_before.z < 0 ? -out.vertical_restitution / st.v_before.z : 0;
  out.restitution = rig.vertical ? out.vertical_restitution : out.speed_restitution;
  out.steps = s.stepCount();
  return out;
}

}  // namespace

DropSeries runDrops(const DropRigDef& rig, const MaterialSet& m, double restitution,
                    std::unique_ptr<Simulation>* last_state, const RunControl& control) {
  DropSeries out;
  out.input_restitution = restitution;
  DropRunState st;
  const PhaseState state{[&st](StateBytesWriter& w) { st.save(w); },
                         [&st](StateBytesReader& r) { st.load(r); }};
  RunControl c = control;  // resumes the first drop only: the later ones start afresh
  std::unique_ptr<Simulation> s;
  while (st.orientation < rig.orientations.size()) {
    s = startDrop(rig, m, rig.orientations[st.orientation], restitution, st);
    RunDriver driver({fallPhase(st), impactPhase(rig, st)}, state);
    const DriverStop stop = driver.run(*s, c);
    c.resume = nullptr;
    if (stop == DriverStop::interrupted) {
      out.interrupted = true;
      out.phase = driver.phaseName() + " of drop " + std::to_string(st.orientation + 1) + " of " +
                  std::to_string(rig.orientations.size());
      break;
    }
    st.done.push_back(finishDrop(rig, *s, st));
    ++st.orientation;
  }
  out.drops = std::move(st.done);
  if (last_state) *last_state = std::move(s);
  if (out.interrupted) return out;
  double sum = 0, sum2 = 0;
  for (size_t k = 0; k < out.drops.size(); ++k) {
    const DropMeasurement& d = out.drops[k];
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

DropMeasurement runDrop(const DropRigDef& rig, const MaterialSet& m, const Quaternion& q,
                        double restitution, std::unique_ptr<Simulation>* final_state) {
  DropRigDef one = rig;
  one.orientations = {q};
  DropSeries d = runDrops(one, m, restitution, final_state);
  return std::move(d.drops.front());
}

}  // namespace graintwin::sim::rigs
