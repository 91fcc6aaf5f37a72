#include "graintwin/sim/rigs/drum_run.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "graintwin/sim/mesh/stl.h"
#include "graintwin/sim/rigs/rig_scene_parts.h"
#include "graintwin/sim/scene_config.h"
#include "graintwin/sim/simulation.h"

namespace graintwin::sim::rigs {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr std::int64_t kProgressEvery = 500;

void addDrumWalls(DrumScene& scene, const DrumRigDef& rig, const std::string& material) {
  SimulationDef& def = scene.def;
  const double r = 0.5 * rig.diameter;
  if (!rig.mesh_file.empty()) {
    MeshWallDef mesh;
    mesh.name = "drum_mesh";
    mesh.material = material;
    StlReport report;
    mesh.mesh =
        std::make_shared<const TriangleMesh>(readStl(rig.mesh_file, rig.mesh_unit, &report));
    printStlWarnings(report, rig.mesh_file, mesh.name);
    mesh.source = rig.mesh_file;
    mesh.orientation = Quaternion::fromAxisAngle({1, 0, 0}, -0.5 * kPi);  // file z -> world y
    scene.mesh = static_cast<int>(def.meshes.size());
    def.meshes.push_back(mesh);
    return;
  }
  const size_t first = def.walls.size();
  WallDef w;  // the mantle, then the end disks at y = 0 and y = depth, all facing the inside
  w.material = material;
  w.radius = r;
  w.name = "drum_wall";
  w.type = WallType::cylinder;
  w.normal = {0, 1, 0};
  w.length = rig.depth;
  def.walls.push_back(w);
  w.name = "drum_front";
  w.type = WallType::disk;
  w.length = 0;
  def.walls.push_back(w);
  w.name = "drum_back";
  w.point = {0, rig.depth, 0};
  w.normal = {0, -1, 0};
  def.walls.push_back(w);
  for (size_t k = first; k < def.walls.size(); ++k) scene.walls.push_back(k);
}

// The mesh's radius about and extent along its file's z axis must be the rig's.
void checkMesh(const DrumScene& scene, const DrumRigDef& rig) {
  if (scene.mesh < 0) return;
  double radius = 0, zmin = 1e300, zmax = -1e300;
  for (const Vec3& v : scene.def.meshes[scene.mesh].mesh->vertices()) {
    radius = std::max(radius, std::hypot(v.x, v.y));
    zmin = std::min(zmin, v.z);
    zmax = std::max(zmax, v.z);
  }
  const InputLocation at{rig.source, 0, 0, "drum.mesh_file"};
  if (std::abs(2 * radius / rig.diameter - 1) > 0.02 ||
      std::abs(zmax - zmin - rig.depth) > 0.02 * rig.depth || std::abs(zmin) > 0.02 * rig.depth)
    GT_INPUT_ERROR(at, "the mesh (diameter " + std::to_string(2 * radius * 1e3) + " mm, z " +
                           std::to_string(zmin * 1e3) + " to " + std::to_string(zmax * 1e3) +
                           " mm) is not the drum of drum.diameter_mm and drum.depth_mm (axis z "
                           "from 0 to the depth expected)");
}

// Pours into a box above the axis, inside the drum, spheres or the material's shapes by their
// fractions.
std::vector<PourDef> drumPours(const DrumRigDef& rig, const MaterialSet& m, size_t count) {
  const double r = 0.5 * rig.diameter;
  const double reach = reachRadius(m);
  PourDef p;
  p.region = PourRegion::box;
  p.region_min = {-0.45 * r + reach, reach, 0.3 * r + reach};
  p.region_max = {0.45 * r - reach, rig.depth - reach, 0.75 * r - reach};
  p.interval = 0.005;
  if (p.region_min.x >= p.region_max.x || p.region_min.y >= p.region_max.y ||
      p.region_min.z >= p.region_max.z)
    GT_INPUT_ERROR((InputLocation{rig.source, 0, 0, "drum.diameter_mm"}),
                   "the drum is too small for the particles to be poured (their reach " +
                       std::to_string(reach * 1e3) + " mm)");
  return rigPours(m, p, count, rig.pour_rate);
}

bool poured(const Simulation& s) {
  return std::all_of(s.pourStates().begin(), s.pourStates().end(),
                     [](const PourState& p) { return p.done; });
}

// Time average of the samples' surfaces (cells with material in at least half of them).
DrumSurface meanSurface(const std::vector<DrumSurface>& samples, const DrumRigDef& rig) {
  DrumSurface mean = samples.front();
  for (size_t k = 0; k < mean.x.size(); ++k) {
    double sum = 0;
    int n = 0;
    for (const DrumSurface& s : samples)
      if (!std::isnan(s.h[k])) {
        sum += s.h[k];
        ++n;
      }
    mean.h[k] = 2 * n >= static_cast<int>(samples.size()) ? sum / n : std::nan("");
  }
  fitDrumSurface(mean, rig.chord_fraction);
  return mean;
}

// What the phases keep: the fill's chunk end (the pour is checked every 0.01 s), the settle's
// start, the samples of the measurement and the next sample's index.
struct DrumTrack {
  double chunk_end = 0;     // s
  double settle_start = 0;  // s
  double first_sample = 0;  // s
  int next_sample = 0;      // k of the next sample at first_sample + k sample_interval
  int right = 0;            // samples rising to the right
  std::vector<DrumSurface> samples;
  DrumSampleHook on_sample;  // not checkpointed: the caller's
};

void saveSurface(StateBytesWriter& w, const DrumSurface& d) {
  w.vec(d.x);
  w.vec(d.h);
  w.pod(d.angle);
  w.pod(d.angle_stderr);
  w.pod(d.slope);
  w.pod<std::uint8_t>(d.rises_to_right);
  w.pod(d.fit_x_min);
  w.pod(d.fit_x_max);
  w.pod(d.points);
  w.pod<std::uint8_t>(d.valid);
}

DrumSurface loadSurface(StateBytesReader& r) {
  DrumSurface d;
  std::uint8_t right = 0, valid = 0;
  r.vec(d.x);
  r.vec(d.h);
  r.pod(d.angle);
  r.pod(d.angle_stderr);
  r.pod(d.slope);
  r.pod(right);
  r.pod(d.fit_x_min);
  r.pod(d.fit_x_max);
  r.pod(d.points);
  r.pod(valid);
  d.rises_to_right = right != 0;
  d.valid = valid != 0;
  return d;
}

PhaseState drumState(const DrumScene& scene, const DrumRigDef& rig, DrumMeasurement& out,
                     DrumTrack& track) {
  PhaseState st;
  st.save = [&out, &track](StateBytesWriter& w) {
    w.pod(track.chunk_end);
    w.pod(track.settle_start);
    w.pod(track.first_sample);
    w.pod(track.next_sample);
    w.pod(track.right);
    w.pod<std::uint8_t>(out.poured);
    w.pod<std::uint8_t>(!out.definition.walls.empty() || !out.definition.meshes.empty());
    w.pod(out.rotation_start);
    w.pod(out.fit_stderr);
    w.vec(out.angle.time);
    w.vec(out.angle.value);
    w.strings(out.warnings);
    w.pod<std::uint64_t>(track.samples.size());
    for (const DrumSurface& d : track.samples) saveSurface(w, d);
  };
  st.load = [&scene, &rig, &out, &track](StateBytesReader& r) {
    std::uint8_t poured_flag = 0, turning = 0;
    std::uint64_t n = 0;
    r.pod(track.chunk_end);
    r.pod(track.settle_start);
    r.pod(track.first_sample);
    r.pod(track.next_sample);
    r.pod(track.right);
    r.pod(poured_flag);
    r.pod(turning);
    r.pod(out.rotation_start);
    r.pod(out.fit_stderr);
    r.vec(out.angle.time);
    r.vec(out.angle.value);
    r.strings(out.warnings);
    r.pod(n);
    if (n > 1000000) r.fail("sample count out of range");
    track.samples.clear();
    for (std::uint64_t k = 0; k < n; ++k) track.samples.push_back(loadSurface(r));
    out.poured = poured_flag != 0;
    if (turning) {
      out.definition = scene.def;
      out.definition.end_time =
          out.rotation_start + rig.rotation_settle_time + rig.window + scene.def.dt;
      const auto turn = drumRotation(rig, out.rotation_start, out.definition.end_time + 1);
      for (size_t w : scene.walls) out.definition.walls[w].motion = turn;
      if (scene.mesh >= 0) out.definition.meshes[scene.mesh].motion = turn;
    }
  };
  return st;
}

// Pours until every particle is placed (checked every 0.01 s) or the fill time limit.
RunPhase drumFill(const DrumRigDef& rig, DrumMeasurement& out, DrumTrack& track) {
  RunPhase p;
  p.name = "fill";
  p.begin = [&track](Simulation& s) { track.chunk_end = s.time() + 0.01; };
  p.end_time = [&rig](const Simulation&) { return rig.fill_time_limit + 0.02; };
  p.done = [&rig, &track](Simulation& s) {
    if (s.time() + 0.5 * s.dt() < track.chunk_end) return false;
    if (poured(s) || s.time() >= rig.fill_time_limit) return true;
    track.chunk_end = s.time() + 0.01;
    return false;
  };
  p.finish = [&out](Simulation& s) {
    out.poured = poured(s);
    if (!out.poured) out.warnings.push_back("not every particle was placed by fill.time_limit_s");
  };
  return p;
}

RunPhase drumSettle(const DrumRigDef& rig, DrumTrack& track) {
  RunPhase p;
  p.name = "settle";
  p.begin = [&track](Simulation& s) { track.settle_start = s.time(); };
  p.end_time = [&rig, &track](const Simulation&) {
    return track.settle_start + rig.fill_settle_time;
  };
  return p;
}

// The drum turns from its start on; the flow settles into the rotation.
RunPhase drumSpinUp(const DrumScene& scene, const DrumRigDef& rig, DrumMeasurement& out) {
  RunPhase p;
  p.name = "spin_up";
  p.begin = [&scene, &rig, &out](Simulation& s) {
    out.rotation_start = s.time();
    const double end = out.rotation_start + rig.rotation_settle_time + rig.window + s.dt();
    out.definition = scene.def;
    out.definition.end_time = end;
    const std::vector<MotionSegmentDef> turn = drumRotation(rig, out.rotation_start, end + 1);
    for (size_t w : scene.walls) {
      out.definition.walls[w].motion = turn;
      s.setWallMotion(w, turn);
    }
    if (scene.mesh >= 0) {
      out.definition.meshes[scene.mesh].motion = turn;
      s.setMeshMotion(static_cast<size_t>(scene.mesh), turn);
    }
  };
  p.end_time = [&rig, &out](const Simulation&) {
    return out.rotation_start + rig.rotation_settle_time;
  };
  return p;
}

// Every sample due by now (at first_sample + k sample_interval, over the window); true once
// the last is taken.
bool takeDueSamples(const Simulation& s, const DrumScene& scene, const DrumRigDef& rig,
                    DrumMeasurement& out, DrumTrack& track) {
  const double r = 0.5 * rig.diameter;
  auto target = [&](int k) { return track.first_sample + k * rig.sample_interval; };
  auto in_window = [&](int k) { return target(k) <= track.first_sample + rig.window + 1e-12; };
  while (in_window(track.next_sample) && s.time() + 0.5 * s.dt() >= target(track.next_sample)) {
    ++track.next_sample;
    std::vector<std::int64_t> body;
    const SphereSet all = drumSpheres(s, &body);
    if (track.on_sample) track.on_sample(all);
    const SphereSet bed = bedSpheres(all, r, 0.1 * maxRadius(scene.def.pours[0].size), body);
    DrumSurface d = measureDrumSurface(bed, r, rig.grid, rig.chord_fraction);
    if (!d.valid) continue;
    out.angle.push(s.time(), d.angle);
    track.right += d.rises_to_right ? 1 : 0;
    out.fit_stderr += d.angle_stderr;
    track.samples.push_back(std::move(d));
  }
  return !in_window(track.next_sample);
}

RunPhase drumMeasure(const DrumScene& scene, const DrumRigDef& rig, DrumMeasurement& out,
                     DrumTrack& track) {
  RunPhase p;
  p.name = "measure";
  p.begin = [&scene, &rig, &out, &track](Simulation& s) {
    track.first_sample = s.time();
    track.next_sample = 0;
    takeDueSamples(s, scene, rig, out, track);
  };
  p.end_time = [&rig, &track](const Simulation&) {
    return track.first_sample + rig.window + rig.sample_interval;
  };
  p.done = [&scene, &rig, &out, &track](Simulation& s) {
    return takeDueSamples(s, scene, rig, out, track);
  };
  return p;
}

}  // namespace

DrumScene buildDrumScene(const DrumRigDef& rig, const MaterialSet& m) {
  DrumScene scene;
  SimulationDef& def = scene.def;
  def.seed = rig.run.seed;
  def.threads = rig.run.threads;
  def.expected_impact_speed = rig.run.expected_impact_speed;
  def.snapshot_interval = rig.run.snapshot_interval;
  scene.cohesion_pp = addRigMaterials(def, m);
  const double r = 0.5 * rig.diameter;
  const double packing =
      rig.packing_fraction > 0 ? rig.packing_fraction : m.fill_bulk_density / m.particle.density;
  const double volume = meanVolume(m.size);
  scene.fill_count = static_cast<size_t>(
      std::llround(rig.fill_fraction * packing * kPi * r * r * rig.depth / volume));
  scene.fill_mass = static_cast<double>(scene.fill_count) * volume * m.particle.density;
  def.pours = drumPours(rig, m, scene.fill_count);
  addDrumWalls(scene, rig, rig.wall == SurfaceKind::particle ? m.particle.name : m.boundary.name);
  checkMesh(scene, rig);
  const double side = r + 0.02;
  def.domain_min = {-side, -0.02, -side};
  def.domain_max = {side, rig.depth + 0.02, side};
  def.end_time = rig.fill_time_limit + rig.fill_settle_time + rig.rotation_settle_time + rig.window;
  def.dt = 1e-5;  // placeholder for the advice below
  const TimeStepAdvice advice = adviseTimeStep(def);
  def.dt = rig.run.dt > 0 ? rig.run.dt
                          : std::min(rig.run.rayleigh_fraction * advice.rayleigh_time,
                                     advice.collision_time / rig.run.collision_steps);
  return scene;
}

std::vector<MotionSegmentDef> drumRotation(const DrumRigDef& rig, double start, double end) {
  MotionSegmentDef seg;
  seg.start = start;
  seg.end = end;
  seg.angular_velocity = {0, rig.rpm * 2 * kPi / 60, 0};
  return {seg};
}

SphereSet drumSpheres(const Simulation& sim, std::vector<std::int64_t>* body) {
  SphereSet s;
  const ParticleArrays& p = sim.particles();
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.inv_mass[i] == 0 && p.body[i] < 0) continue;
    s.centre.push_back(p.position[i]);
    s.radius.push_back(p.radius[i]);
    // Clump members by their body, free spheres by their id (offset past every body index).
    if (body)
      body->push_back(p.body[i] >= 0 ? p.body[i] : static_cast<std::int64_t>(p.size()) + p.id[i]);
  }
  return s;
}

DrumMeasurement runDrum(const DrumScene& scene, const DrumRigDef& rig,
                        const std::function<void(const Simulation&)>& progress,
                        std::unique_ptr<Simulation>* final_state, const RunControl& control,
                        const DrumSampleHook& on_sample) {
  DrumMeasurement out;
  DrumTrack track;
  track.on_sample = on_sample;
  auto s = std::make_unique<Simulation>(scene.def);
  RunDriver driver({drumFill(rig, out, track), drumSettle(rig, track), drumSpinUp(scene, rig, out),
                    drumMeasure(scene, rig, out, track)},
                   drumState(scene, rig, out, track));
  const RunControl c =
      withRigProgress(control, kProgressEvery, [&](const Simulation& sim, const PhaseProgress& p) {
        if (progress && !p.phase_end) progress(sim);
      });
  const DriverStop stop = driver.run(*s, c);
  out.phase = driver.phaseName();
  out.end_time = s->time();
  out.steps = s->stepCount();
  out.particles = s->particles().size();
  if (stop == DriverStop::interrupted) {
    out.interrupted = true;
    if (final_state) *final_state = std::move(s);
    return out;
  }
  const std::vector<DrumSurface>& samples = track.samples;
  const int right = track.right;
  out.samples = static_cast<int>(samples.size());
  if (out.samples == 0) {
    out.warnings.push_back("no free surface found in the window");
  } else {
    double sum = 0, sum2 = 0;
    for (double a : out.angle.value) {
      sum += a;
      sum2 += a * a;
    }
    const double n = out.samples;
    out.dynamic_angle = sum / n;
    out.dynamic_angle_std = n > 1 ? std::sqrt(std::max(0.0, (sum2 - sum * sum / n) / (n - 1))) : 0;
    out.fit_stderr /= n;
    out.rises_to_right = 2 * right > out.samples;
    out.surface = meanSurface(samples, rig);
  }
  if (final_state) *final_state = std::move(s);
  return out;
}

}  // namespace graintwin::sim::rigs
