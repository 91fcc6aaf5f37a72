#include "graintwin/sim/simulation.h"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "body_kernels.h"
#include "body_lanes.h"
#include "domain_box.h"
#include "pair_kernels.h"
#include "graintwin/core/error.h"
#include "graintwin/sim/contact/limited_damping.h"
#include "work_partition.h"

namespace graintwin::sim {

namespace {

enum BlowUpReason { kNotFinite = 1, kOutsideDomain = 2, kTooFast = 3, kEnergyJump = 4 };

// Steps between kinetic-energy checks, and the growth between two checks that counts as a jump
// (beyond what gravity and the walls can supply).
constexpr std::int64_t kEnergyCheckEvery = 100;
constexpr double kEnergyJumpFactor = 100;
// Particles per chunk of the threads' work (work_partition.h): a few microseconds of the pair
// pass, so that a thread the machine holds up leaves little for the others to wait for, and
// ~40 chunks per thread in settle10k, whose hand-out costs nothing measurable.
constexpr std::int32_t kParticleChunk = 128;
// Steps between comparisons of the threads' busy times, and the difference (relative to their
// mean) that moves the split between them (thread_split.h).
constexpr std::int64_t kRebalanceEvery = 100;
constexpr double kRebalanceTolerance = 0.02;
// Default Verlet skin as a fraction of the largest radius (25 % of the largest diameter). The
// list is rebuilt when a particle has moved half the skin: in a settled bed the extra pairs of
// a wider skin cost nothing measurable (settle10k 10.27 vs 10.25 M particle-steps/s at 0.5 and
// 0.2; at 1.0 it falls to 8.2), while in flows (a pour, a slump) the fastest grains set the
// rebuild rate: bench slump60 68 s instead of 78 s (one thread, quiet machine).
constexpr double kDefaultSkinFraction = 0.5;

// 1/2 omega . L [J] of a body, from its body-frame angular momentum `lb` [kg m^2/s] and inverse
// principal moments `inv_inertia` [1/(kg m^2)].
double kineticEnergyOfSpin(const Vec3& lb, const Vec3& inv_inertia) {
  return 0.5 *
         (lb.x * lb.x * inv_inertia.x + lb.y * lb.y * inv_inertia.y + lb.z * lb.z * inv_inertia.z);
}

}  // namespace

Simulation::Simulation(SimulationDef def) : def_(std::move(def)) {
  validate(def_);
  setThreads(def_.threads);
  layout_.rolling = def_.rolling_model == RollingModelKind::epsd;
  layout_.spin_resistance = def_.rolling_model == RollingModelKind::edem;
  layout_.bridges = def_.cohesion_model == CohesionModelKind::capillary;
  advice_ = adviseTimeStep(def_);
  if (advice_.unsafe && !def_.allow_unsafe_dt) {
    std::ostringstream s;
    s << "time step " << def_.dt << " s is unsafe: Rayleigh time " << advice_.rayleigh_time
      << " s, Hertz collision time " << advice_.collision_time
      << " s; use dt <= " << advice_.suggested_dt << " s (or set allow_unsafe_dt = true)";
    GT_INPUT_ERROR((InputLocation{"", 0, 0, "simulation.dt_s"}), s.str());
  }
  placeParticles();
  resolveCoefficients();
  deletions_.assign(1 + def_.sinks.size(), DeletionCount{});
  for (const auto& w : def_.walls) {
    WallState state;
    state.def = w;
    state.def.normal = normalizedOrZero(w.normal);
    walls_.push_back(state);
    wall_history_.push_back(WallForceHistory{w.name, {}, {}, {}});
  }
  for (const auto& m : def_.meshes) {
    meshes_.push_back(makeMeshWallState(m));
    wall_history_.push_back(WallForceHistory{m.name, {}, {}, {}});
  }
  wall_force_accum_.assign(wall_history_.size(), Vec3{});
  wall_torque_accum_.assign(wall_history_.size(), Vec3{});
  double max_radius = 0;
  for (double r : particles_.radius) max_radius = std::max(max_radius, r);
  skin_ = def_.skin > 0 ? def_.skin : kDefaultSkinFraction * max_radius;
  wall_reach_ = norm(def_.domain_max - def_.domain_min);
  if (particles_.size() > 0) {
    rebuildLists();
    rebuildMemberLists();
  }
  computeForces();
  recordWalls();
}

void Simulation::particlesChanged() {
  rebuildMemberLists();
  double max_radius = 0;
  for (double r : particles_.radius) max_radius = std::max(max_radius, r);
  if (def_.skin <= 0) skin_ = std::max(skin_, kDefaultSkinFraction * max_radius);
  if (particles_.size() > 0) {
    rebuildLists();
    rebuildMemberLists();
  }
  max_displacement_ = 0;
  wall_displacement_ = 0;
}

void Simulation::rebuildLists(const std::vector<std::uint8_t>* removed) {
  neighbors_.build(particles_, walls_, skin_ + interaction_range_, layout_, threads_, removed);
  if (!meshes_.empty())
    neighbors_.buildMeshRows(particles_, meshes_, skin_ + interaction_range_, layout_);
  // The build reordered the particles: their learnt costs move with them.
  if (!split_.bounds().empty()) split_.reorder(neighbors_.lastOrder());
}

const std::vector<std::int32_t>& Simulation::threadRanges() {
  const auto n = static_cast<std::int32_t>(particles_.size());
  if (!split_.fits(n, threads_)) split_.reset(estimatedParticleCosts(), threads_);
  return split_.bounds();
}

std::vector<double> Simulation::estimatedParticleCosts() const {
  const auto n = static_cast<std::int32_t>(particles_.size());
  const ParticleArrays& p = particles_;
  const NeighborList& nl = neighbors_;
  std::vector<double> cost(n, 1.0);
  const bool listed = nl.offsets.size() == static_cast<size_t>(n) + 1 &&
                      nl.wall_offsets.size() == nl.offsets.size();
  if (!listed) return cost;
  const bool meshed = nl.mesh_row_offsets.size() == nl.offsets.size();
  // In units of one contact (~50 ns in the pair pass): a listed pair or wall apart costs a tenth
  // (a distance check), a particle's drift, gather and kick half, a candidate triangle a fifth.
  // Only a first guess: the threads' timings correct it (ThreadSplit::rebalance).
#pragma omp parallel for num_threads(threads_) schedule(static) if (n >= kMinParallelParticles)
  for (std::int32_t i = 0; i < n; ++i) {
    double c = 0.5;
    for (std::int32_t s = nl.offsets[i]; s < nl.offsets[i + 1]; ++s) {
      const std::int32_t j = nl.neighbor[s];
      const double rsum = p.radius[i] + p.radius[j];
      c += norm2(p.position[i] - p.position[j]) < rsum * rsum ? 1.0 : 0.1;
    }
    for (std::int32_t s = nl.wall_offsets[i]; s < nl.wall_offsets[i + 1]; ++s) {
      Vec3 normal;
      double dist;
      const bool touching =
          wallDistance(walls_[nl.wall_index[s]].def, p.position[i], p.radius[i], normal, dist) &&
          dist < p.radius[i];
      c += touching ? 1.0 : 0.1;
    }
    if (meshed)
      for (std::int32_t r = nl.mesh_row_offsets[i]; r < nl.mesh_row_offsets[i + 1]; ++r)
        c += 0.2 * (nl.mesh_cand_offsets[r + 1] - nl.mesh_cand_offsets[r]);
    cost[i] = c;
  }
  return cost;
}

namespace {
void checkSegments(const std::vector<MotionSegmentDef>& motion, double now,
                   const std::string& what) {
  for (size_t s = 0; s < motion.size(); ++s) {
    if (!(motion[s].end > motion[s].start))
      GT_INPUT_ERROR((InputLocation{"", 0, 0, what + ".motion[" + std::to_string(s) + "]"}),
                     "end must be after start");
    if (motion[s].start < now - 1e-12)
      GT_INPUT_ERROR(
          (InputLocation{"", 0, 0, what + ".motion[" + std::to_string(s) + "]"}),
          "a new motion segment cannot start in the past (t = " + std::to_string(now) + " s)");
  }
}
}  // namespace

void Simulation::setWallMotion(size_t wall, std::vector<MotionSegmentDef> motion) {
  GT_ASSERT(wall < walls_.size());
  checkSegments(motion, time_, "wall[" + std::to_string(wall) + "]");
  walls_[wall].def.motion = std::move(motion);
}

void Simulation::setMeshMotion(size_t mesh, std::vector<MotionSegmentDef> motion) {
  GT_ASSERT(mesh < meshes_.size());
  checkSegments(motion, time_, "mesh[" + std::to_string(mesh) + "]");
  meshes_[mesh].def.motion = std::move(motion);
}

void Simulation::setThreads(int threads) {
  threads_ = threads > 0 ? threads : omp_get_max_threads();
}

void Simulation::placeParticles() {
  std::map<std::string, std::int32_t> material_index;
  for (size_t m = 0; m < def_.materials.size(); ++m)
    material_index[def_.materials[m].name] = static_cast<std::int32_t>(m);
  for (const auto& shape : def_.shapes) shape_properties_.push_back(computeShapeProperties(shape));
  auto shapeOf = [&](const LatticeFillDef& fill) {
    std::int32_t shape = -1;
    for (size_t k = 0; k < def_.shapes.size(); ++k)
      if (def_.shapes[k].name == fill.shape) shape = static_cast<std::int32_t>(k);
    return shape;
  };
  struct Lattice {
    double pitch;
    long nx, ny, nz;
  };
  auto latticeOf = [&](const LatticeFillDef& fill, std::int32_t shape) {
    // The lattice pitch leaves room for the largest particle in any orientation.
    const double largest = shape < 0
                               ? maxRadius(fill.size)
                               : maxRadius(fill.size) / shape_properties_[shape].equivalent_radius *
                                     shape_properties_[shape].bounding_radius;
    const double pitch = fill.spacing_factor * 2 * largest;
    const Vec3 extent = fill.region_max - fill.region_min;
    // At most count sites a row: the same sites for every k < count, and no overflow.
    const double most = static_cast<double>(fill.count);
    return Lattice{pitch, static_cast<long>(std::min(std::floor(extent.x / pitch), most)),
                   static_cast<long>(std::min(std::floor(extent.y / pitch), most)),
                   static_cast<long>(std::min(std::floor(extent.z / pitch), most))};
  };
  // Every fill's lattice must hold its count, checked before anything is allocated or drawn.
  for (size_t f = 0; f < def_.fills.size(); ++f) {
    const LatticeFillDef& fill = def_.fills[f];
    const auto [pitch, nx, ny, nz] = latticeOf(fill, shapeOf(fill));
    // In double: the rows are capped at count, but their product may still overflow a long.
    // (A cap changes the product only where it already holds count.)
    const double sites = static_cast<double>(std::max(0L, nx)) *
                         static_cast<double>(std::max(0L, ny)) *
                         static_cast<double>(std::max(0L, nz));
    if (!(sites >= static_cast<double>(fill.count))) {
      std::ostringstream s;
      s << "the fill region holds " << (std::isfinite(sites) ? sites : 0.0)
        << " lattice sites at pitch " << pitch << " m, fewer than count = " << fill.count
        << "; enlarge the region";
      GT_INPUT_ERROR((InputLocation{"", 0, 0, "fill[" + std::to_string(f) + "].count"}), s.str());
    }
  }
  size_t expected = def_.spheres.size();
  for (const auto& fill : def_.fills) {
    size_t members = 1;
    for (size_t k = 0; k < def_.shapes.size(); ++k)
      if (def_.shapes[k].name == fill.shape) members = def_.shapes[k].members.size();
    expected += fill.count * members;
  }
  particles_.reserve(expected);
  std::int64_t next_id = 0;
  for (const auto& s : def_.spheres) {
    const std::int32_t m = material_index.at(s.material);
    particles_.add(next_id++, s.position, s.velocity, s.angular_velocity, s.radius,
                   def_.materials[m].density, m, s.frozen);
  }
  Random random(def_.seed);
  for (size_t f = 0; f < def_.fills.size(); ++f) {
    const LatticeFillDef& fill = def_.fills[f];
    const std::int32_t m = material_index.at(fill.material);
    const std::vector<double> radii = sampleRadii(fill.size, fill.count, random);
    const std::int32_t shape = shapeOf(fill);
    const auto [pitch, nx, ny, nz] = latticeOf(fill, shape);  // holds count: checked above
    GT_ASSERT(nx > 0 && ny > 0 && nz > 0);
    for (size_t k = 0; k < fill.count; ++k) {
      const long ix = static_cast<long>(k) % nx, iy = (static_cast<long>(k) / nx) % ny,
                 iz = static_cast<long>(k) / (nx * ny);
      const double r = shape < 0 ? radii[k]
                                 : radii[k] / shape_properties_[shape].equivalent_radius *
                                       shape_properties_[shape].bounding_radius;
      const double play = 0.5 * (pitch - 2 * r);  // room to jitter without overlap
      Vec3 x = fill.region_min + Vec3{(ix + 0.5) * pitch, (iy + 0.5) * pitch, (iz + 0.5) * pitch};
      x += Vec3{random.uniform(-play, play), random.uniform(-play, play),
                random.uniform(-play, play)};
      if (!inside(x, def_.domain_min, def_.domain_max)) {  // it would "blow up" at step 1
        const bool low =
            x.x < def_.domain_min.x || x.y < def_.domain_min.y || x.z < def_.domain_min.z;
        GT_INPUT_ERROR((InputLocation{"", 0, 0,
                                      "fill[" + std::to_string(f) +
                                          (low ? "].region_min_m" : "].region_max_m")}),
                       "the lattice puts particle " + std::to_string(k) + " of the fill at " +
                           vecText(x) + " m, outside the domain " + vecText(def_.domain_min) +
                           " - " + vecText(def_.domain_max) +
                           " m: keep the fill region (as far as count fills it) inside "
                           "simulation.domain_min_m..domain_max_m");
      }
      const double j = fill.velocity_jitter;
      const Vec3 v =
          fill.velocity + Vec3{random.uniform(-j, j), random.uniform(-j, j), random.uniform(-j, j)};
      if (shape < 0) {
        particles_.add(next_id++, x, v, {}, r, def_.materials[m].density, m, false);
      } else {
        const double factor = radii[k] / shape_properties_[shape].equivalent_radius;
        addClump(shape, factor, m, x, randomOrientation(random), v, {}, next_id);
      }
    }
  }
  next_particle_id_ = next_id;
  for (size_t k = 0; k < def_.pours.size(); ++k) {
    pour_states_.push_back(PourState{0, def_.pours[k].start, 0, false});
    pour_random_.emplace_back(def_.seed * 1000003ull + 7919ull * (k + 1));
    pour_pending_.emplace_back();
  }
  drawPackCounts();
  rebuildMemberLists();
}

void Simulation::resolveCoefficients() {
  const size_t nm = def_.materials.size();
  auto find = [&](const std::string& a, const std::string& b) -> const InteractionDef* {
    for (const auto& i : def_.interactions)
      if ((i.material_a == a && i.material_b == b) || (i.material_a == b && i.material_b == a))
        return &i;
    return nullptr;
  };
  auto coefficients = [&](const MaterialDef& a, const MaterialDef& b, const InteractionDef& i) {
    InteractionCoefficients c;
    c.hertz.E_star = effectiveYoungsModulus(a.youngs_modulus, a.poisson_ratio, b.youngs_modulus,
                                            b.poisson_ratio);
    c.hertz.G_star =
        effectiveShearModulus(a.youngs_modulus, a.poisson_ratio, b.youngs_modulus, b.poisson_ratio);
    c.hertz.beta_t = dampingRatio(i.restitution);
    c.hertz.beta = i.limit_normal_force ? limitedDampingRatio(i.restitution) : c.hertz.beta_t;
    if (i.limit_normal_force) c.hertz.min_normal = 0;
    c.hertz.mu_s = i.static_friction;
    c.mu_r = i.rolling_friction;
    c.rolling_damping = i.rolling_damping;
    c.cohesion_energy_density = i.cohesion_energy_density;
    c.surface_tension = i.surface_tension;
    c.contact_angle = i.contact_angle;
    c.bridge_volume = i.bridge_volume;
    c.bridge_liquid_ratio =
        i.bridge_volume > 0 || i.moisture_content <= 0
            ? 0.0
            : bridgeVolumeFromMoisture(1.0, 0.0, a.density, i.liquid_density, i.moisture_content,
                                       i.bridges_per_particle);
    return c;
  };
  // Which particle materials are in use, now or once poured: only their interactions are
  // required.
  std::vector<bool> used(nm, false);
  for (std::int32_t m : particles_.material) used[m] = true;
  for (const auto& pour : def_.pours)
    for (size_t m = 0; m < nm; ++m)
      if (def_.materials[m].name == pour.material) used[m] = true;
  pair_coefficients_.assign(nm * nm, InteractionCoefficients{});
  for (size_t a = 0; a < nm; ++a)
    for (size_t b = 0; b < nm; ++b) {
      const InteractionDef* i = find(def_.materials[a].name, def_.materials[b].name);
      if (!i && (!used[a] || !used[b])) continue;  // never needed by the particles present
      if (!i)
        GT_INPUT_ERROR((InputLocation{"", 0, 0, "interaction"}),
                       "no [[interaction]] between '" + def_.materials[a].name + "' and '" +
                           def_.materials[b].name + "'");
      pair_coefficients_[a * nm + b] = coefficients(def_.materials[a], def_.materials[b], *i);
    }
  // Walls and meshes alike: one row of coefficients per surface, against every particle material.
  auto surfaceCoefficients = [&](const std::string& material, const std::string& label,
                                 InteractionCoefficients* row) {
    const auto wm = std::find_if(def_.materials.begin(), def_.materials.end(),
                                 [&](const MaterialDef& m) { return m.name == material; });
    for (size_t a = 0; a < nm; ++a) {
      const InteractionDef* i = find(def_.materials[a].name, wm->name);
      if (!i && !used[a]) continue;
      if (!i)
        GT_INPUT_ERROR((InputLocation{"", 0, 0, "interaction"}),
                       "no [[interaction]] between '" + def_.materials[a].name + "' and '" +
                           wm->name + "' (" + label + ")");
      row[a] = coefficients(def_.materials[a], *wm, *i);
    }
  };
  wall_coefficients_.assign(def_.walls.size() * nm, InteractionCoefficients{});
  for (size_t w = 0; w < def_.walls.size(); ++w)
    surfaceCoefficients(def_.walls[w].material, "wall '" + def_.walls[w].name + "'",
                        wall_coefficients_.data() + w * nm);
  mesh_coefficients_.assign(def_.meshes.size() * nm, InteractionCoefficients{});
  for (size_t w = 0; w < def_.meshes.size(); ++w)
    surfaceCoefficients(def_.meshes[w].material, "mesh '" + def_.meshes[w].name + "'",
                        mesh_coefficients_.data() + w * nm);
  if (def_.cohesion_model == CohesionModelKind::capillary) {
    // The longest bridge: the largest volume any pair can have.
    double r_max = 0;
    for (double r : particles_.radius) r_max = std::max(r_max, r);
    // Particles poured later too (a bound for clump members: the shape's bounding radius), or
    // the bridges of a poured bed would be cut at the skin and never reach across a mesh's gap.
    for (const auto& pour : def_.pours) {
      double to_bounding = 1;
      for (size_t k = 0; k < def_.shapes.size(); ++k)
        if (def_.shapes[k].name == pour.shape)
          to_bounding =
              shape_properties_[k].bounding_radius / shape_properties_[k].equivalent_radius;
      r_max = std::max(r_max, maxRadius(pour.size) * to_bounding);
    }
    const double v_max = 2 * 4.0 / 3.0 * M_PI * r_max * r_max * r_max;
    for (const auto* table : {&pair_coefficients_, &wall_coefficients_, &mesh_coefficients_})
      for (const auto& c : *table) {
        const double volume = c.bridge_volume > 0 ? c.bridge_volume : v_max * c.bridge_liquid_ratio;
        if (volume > 0 && c.surface_tension > 0)
          interaction_range_ =
              std::max(interaction_range_, capillaryRuptureDistance(c.contact_angle, volume));
      }
  }
}

namespace {
// Volume [m^3] of the bridge between spheres of radii r_i and r_j (r_j = 0: a wall).
inline double bridgeVolume(const InteractionCoefficients& c, double r_i, double r_j) {
  if (c.bridge_volume > 0) return c.bridge_volume;
  constexpr double k = 4.0 / 3.0 * M_PI;
  return k * (r_i * r_i * r_i + r_j * r_j * r_j) * c.bridge_liquid_ratio;
}
}  // namespace

void Simulation::computeForces() {
  withContactModel(def_.rolling_model, def_.cohesion_model,
                   [this]<class Evaluator>() { computeForcesWith<Evaluator>(); });
}

// Contacts of particle i with the mesh of row r: each found contact takes the history slot
// whose last normal is closest to its own (or a free one); slots left over are cleared. With
// capillary bridges the surface is searched out to the longest bridge, and a feature beyond the
// radius acts as a plane wall's does: across the gap while the slot it matches holds a bridge
// (formed in contact), until the gap reaches the rupture distance.
template <class Evaluator>
void Simulation::meshRowContacts(std::int32_t r, std::int32_t i, Vec3& f, Vec3& t, double& spin) {
  constexpr int K = kMeshContactSlots;
  constexpr bool epsd = Evaluator::rolling_history;
  constexpr bool capillary = Evaluator::capillary;
  ParticleArrays& p = particles_;
  NeighborList& nl = neighbors_;
  const std::int32_t m = nl.mesh_row_mesh[r];
  const MeshWallState& mesh = meshes_[m];
  const Vec3 xi = p.position[i];
  const double ri = p.radius[i];
  MeshContact found[K];
  const std::int32_t c0 = nl.mesh_cand_offsets[r];
  const double reach = capillary ? ri + interaction_range_ : ri;
  const int count =
      sphereMeshContacts(*mesh.def.mesh, nl.mesh_candidates.data() + c0,
                         nl.mesh_cand_offsets[r + 1] - c0, mesh.toMesh(xi), reach, found, K);
  bool taken[K] = {};
  Vec3 on_mesh, torque_on_mesh;
  const InteractionCoefficients& coef =
      mesh_coefficients_[m * def_.materials.size() + p.material[i]];
  const double bridge_volume = capillary ? bridgeVolume(coef, ri, 0.0) : 0.0;
  Vec3 unused_rolling;
  for (int c = 0; c < count; ++c) {
    const Vec3 normal = mesh.orientation.rotate(found[c].normal);
    int slot = -1;
    double best = 0.5;  // within 60 degrees: the same contact moving over the surface
    for (int k = 0; k < K; ++k) {
      const std::int32_t h = r * K + k;
      if (taken[k] || !nl.mesh_active[h]) continue;
      const double alignment = dot(nl.mesh_normal[h], normal);
      if (alignment > best) {
        best = alignment;
        slot = k;
      }
    }
    if constexpr (capillary) {
      if (found[c].distance >= ri) {  // apart: only a bridge formed before acts
        const double gap = found[c].distance - ri;
        if (slot < 0 || !nl.mesh_bridge[r * K + slot] ||
            gap >= capillaryRuptureDistance(coef.contact_angle, bridge_volume))
          continue;  // none, or ruptured: the slot is cleared below
        taken[slot] = true;
        const std::int32_t h = r * K + slot;
        nl.mesh_normal[h] = normal;
        nl.mesh_shear[h] = {};
        ContactInput in;
        in.gap = gap;
        in.bridge_volume = bridge_volume;
        in.n = normal;
        in.radius_i = ri;
        in.R_star = ri;
        const ContactOutput out = Evaluator::evaluateBridge(coef, in);
        f += out.force_i;
        on_mesh -= out.force_i;
        const Vec3 point = xi - found[c].distance * normal;
        torque_on_mesh += cross(point - mesh.translation, -out.force_i);
        continue;
      }
    }
    for (int k = 0; k < K && slot < 0; ++k)
      if (!taken[k] && !nl.mesh_active[r * K + k]) slot = k;
    if (slot < 0) continue;  // more contacts than slots: cannot happen with count <= K
    taken[slot] = true;
    const std::int32_t h = r * K + slot;
    if (!nl.mesh_active[h]) {
      nl.mesh_shear[h] = {};
      if constexpr (epsd) nl.mesh_rolling[h] = {};
    }
    nl.mesh_active[h] = 1;
    nl.mesh_normal[h] = normal;
    ContactInput in;
    in.n = normal;
    in.delta = ri - found[c].distance;
    in.radius_i = ri;
    in.R_star = ri;
    in.m_star = p.mass[i];
    if constexpr (epsd) in.I_r = 1.0 / p.inv_rolling_inertia[i];
    const Vec3 contact = xi - (ri - 0.5 * in.delta) * normal;
    in.v_rel = p.velocity[i] - mesh.velocityAt(contact);
    in.omega_i = p.omega[i];
    in.omega_j = mesh.angular_velocity;
    if constexpr (capillary) {
      nl.mesh_bridge[h] = 1;
      in.bridge_volume = bridge_volume;
    }
    const ContactHistory history{&nl.mesh_shear[h], epsd ? &nl.mesh_rolling[h] : &unused_rolling};
    const ContactOutput out = Evaluator::evaluate(coef, in, def_.dt, history);
    f += out.force_i;
    t += out.torque_i;
    if constexpr (Evaluator::resists_spin) spin += out.rolling_i;
    on_mesh -= out.force_i;
    torque_on_mesh += cross(contact - mesh.translation, -out.force_i);
  }
  for (int k = 0; k < K; ++k)
    if (!taken[k]) {
      nl.mesh_active[r * K + k] = 0;
      if constexpr (capillary) nl.mesh_bridge[r * K + k] = 0;
    }
  nl.mesh_force[r] = on_mesh;
  nl.mesh_torque[r] = torque_on_mesh;
}

template <class Evaluator>
void Simulation::pairPass(const IndexRange& particles) {
  ParticleArrays& p = particles_;
  NeighborList& nl = neighbors_;
  const size_t nm = def_.materials.size();
  const double dt = def_.dt;
  const Vec3 g = def_.gravity;
  const InteractionCoefficients* pair_c = pair_coefficients_.data();
  constexpr bool epsd = Evaluator::rolling_history;
  constexpr bool resist = Evaluator::resists_spin;
  constexpr bool capillary = Evaluator::capillary;
  Vec3 unused_rolling;  // the history slot of models that keep no rolling history
  for (std::int32_t i = particles.first, last = particles.last; i < last; ++i) {
    const Vec3 xi = p.position[i], vi = p.velocity[i], wi = p.omega[i];
    const double ri = p.radius[i], inv_mi = p.inv_mass[i];
    const std::int32_t mi = p.material[i];
    Vec3 f = p.body[i] < 0 ? p.mass[i] * g : Vec3{};  // a clump's weight acts at its COM
    Vec3 t;
    double spin = 0;
    for (std::int32_t s = nl.offsets[i], end = nl.offsets[i + 1]; s < end; ++s) {
      const std::int32_t j = nl.neighbor[s];
      const Vec3 d = xi - p.position[j];
      const double rsum = ri + p.radius[j];
      const double d2 = norm2(d);
      const InteractionCoefficients& coef = pair_c[mi * nm + p.material[j]];
      if (d2 >= rsum * rsum) {
        if constexpr (capillary) {
          if (nl.bridge[s]) {
            const double dist = std::sqrt(d2);
            ContactInput in;
            in.gap = dist - rsum;
            in.bridge_volume = bridgeVolume(coef, ri, p.radius[j]);
            if (in.gap < capillaryRuptureDistance(coef.contact_angle, in.bridge_volume)) {
              in.n = d * (1.0 / dist);
              in.radius_i = ri;
              in.radius_j = p.radius[j];
              in.R_star = ri * in.radius_j / rsum;
              const ContactOutput out = Evaluator::evaluateBridge(coef, in);
              f += out.force_i;
              nl.shear[s] = {};
              storeComponents(nl.reaction_force[s], -out.force_i);
              nl.reaction_torque[s] = {};
              if constexpr (resist) nl.reaction_spin_resistance[s] = 0;
              continue;
            }
            nl.bridge[s] = 0;  // ruptured
          }
        }
        clearSlotApart<Evaluator>(s);
        continue;
      }
      const double dist = std::sqrt(d2);
      ContactInput in;
      in.n = d * (1.0 / dist);
      in.delta = rsum - dist;
      in.radius_i = ri;
      in.radius_j = p.radius[j];
      in.R_star = ri * in.radius_j / rsum;
      in.m_star = 1.0 / (inv_mi + p.inv_mass[j]);
      if constexpr (epsd) in.I_r = 1.0 / (p.inv_rolling_inertia[i] + p.inv_rolling_inertia[j]);
      in.v_rel = vi - p.velocity[j];
      in.omega_i = wi;
      in.omega_j = p.omega[j];
      if constexpr (capillary) {
        nl.bridge[s] = 1;
        in.bridge_volume = bridgeVolume(coef, ri, in.radius_j);
      }
      const ContactHistory history{&nl.shear[s], epsd ? &nl.rolling[s] : &unused_rolling};
      const ContactOutput out = Evaluator::evaluate(coef, in, dt, history);
      f += out.force_i;
      t += out.torque_i;
      storeComponents(nl.reaction_force[s], -out.force_i);
      storeComponents(nl.reaction_torque[s], out.torque_j);
      if constexpr (resist) {
        spin += out.rolling_i;
        nl.reaction_spin_resistance[s] = out.rolling_j;
      }
    }
    surfaceContacts<Evaluator>(i, f, t, spin);
    storeComponents(p.force[i], f);
    storeComponents(p.torque[i], t);
    if constexpr (resist) p.spin_resistance[i] = spin;
  }
}

template <class Evaluator>
void Simulation::surfaceContacts(std::int32_t i, Vec3& f, Vec3& t, double& spin) {
  ParticleArrays& p = particles_;
  NeighborList& nl = neighbors_;
  const size_t nm = def_.materials.size();
  const double dt = def_.dt;
  const InteractionCoefficients* wall_c = wall_coefficients_.data();
  constexpr bool epsd = Evaluator::rolling_history;
  constexpr bool resist = Evaluator::resists_spin;
  constexpr bool capillary = Evaluator::capillary;
  Vec3 unused_rolling;  // the history slot of models that keep no rolling history
  const Vec3 xi = p.position[i], vi = p.velocity[i], wi = p.omega[i];
  const double ri = p.radius[i];
  const std::int32_t mi = p.material[i];
  for (std::int32_t s = nl.wall_offsets[i], end = nl.wall_offsets[i + 1]; s < end; ++s) {
    const std::int32_t w = nl.wall_index[s];
    const WallState& wall = walls_[w];
    Vec3 normal;
    double dist;
    const InteractionCoefficients& coef = wall_c[w * nm + mi];
    const bool near = wallDistance(wall.def, xi, ri + interaction_range_, normal, dist);
    if (!near || dist >= ri) {
      if constexpr (capillary) {
        if (near && nl.wall_bridge[s]) {
          ContactInput in;
          in.gap = dist - ri;
          in.bridge_volume = bridgeVolume(coef, ri, 0.0);
          if (in.gap < capillaryRuptureDistance(coef.contact_angle, in.bridge_volume)) {
            in.n = normal;
            in.radius_i = ri;
            in.R_star = ri;
            const ContactOutput out = Evaluator::evaluateBridge(coef, in);
            f += out.force_i;
            nl.wall_shear[s] = {};
            nl.wall_force[s] = -out.force_i;
            nl.wall_torque[s] = cross(xi - dist * normal - wall.def.point, -out.force_i);
            continue;
          }
        }
        nl.wall_bridge[s] = 0;
      }
      nl.wall_shear[s] = {};
      if constexpr (epsd) nl.wall_rolling[s] = {};
      nl.wall_force[s] = {};
      nl.wall_torque[s] = {};
      continue;
    }
    ContactInput in;
    in.n = normal;
    in.delta = ri - dist;
    in.radius_i = ri;
    in.radius_j = 0;
    in.R_star = ri;
    in.m_star = p.mass[i];
    if constexpr (epsd) in.I_r = 1.0 / p.inv_rolling_inertia[i];
    const Vec3 contact = xi - (ri - 0.5 * in.delta) * normal;
    in.v_rel = vi - wallVelocityAt(wall, contact);
    in.omega_i = wi;
    in.omega_j = wall.angular_velocity;
    if constexpr (capillary) {
      nl.wall_bridge[s] = 1;
      in.bridge_volume = bridgeVolume(coef, ri, 0.0);
    }
    const ContactHistory history{&nl.wall_shear[s], epsd ? &nl.wall_rolling[s] : &unused_rolling};
    const ContactOutput out = Evaluator::evaluate(coef, in, dt, history);
    f += out.force_i;
    t += out.torque_i;
    storeComponents(nl.wall_force[s], -out.force_i);
    storeComponents(nl.wall_torque[s], cross(contact - wall.def.point, -out.force_i));
    if constexpr (resist) spin += out.rolling_i;
  }
  for (std::int32_t r = nl.mesh_row_offsets.empty() ? 0 : nl.mesh_row_offsets[i],
                    end = nl.mesh_row_offsets.empty() ? 0 : nl.mesh_row_offsets[i + 1];
       r < end; ++r)
    meshRowContacts<Evaluator>(r, i, f, t, spin);
}

template <class Evaluator>
void Simulation::clearSlotApart(std::int32_t s) {
  NeighborList& nl = neighbors_;
  nl.shear[s] = {};
  if constexpr (Evaluator::rolling_history) nl.rolling[s] = {};
  nl.reaction_force[s] = {};
  nl.reaction_torque[s] = {};
  if constexpr (Evaluator::resists_spin) nl.reaction_spin_resistance[s] = 0;
}

// Branch-free: whether a listed pair touches is as good as random in a dense bed, and a
// mispredicted branch per pair cost more than writing every slot: each slot's reactions are
// zeroed (the kernel then writes those of the contacts), its spring kept only in contact.
template <class Evaluator>
void Simulation::triagePairs(const IndexRange& particles, PairContactBatch& batch) {
  static_assert(!Evaluator::rolling_history && !Evaluator::capillary);
  const ParticleArrays& p = particles_;
  NeighborList& nl = neighbors_;
  const std::int32_t* neighbor = nl.neighbor.data();
  const Vec3* position = p.position.data();
  const double* radius = p.radius.data();
  Vec3* shear = nl.shear.data();
  Vec3* reaction_force = nl.reaction_force.data();
  Vec3* reaction_torque = nl.reaction_torque.data();
  batch.reserveSlots(nl.offsets[particles.last] - nl.offsets[particles.first]);
  std::int32_t* slot = batch.slot.data();
  std::int32_t* first = batch.first.data();
  size_t count = 0;
  auto keepIf = [](std::uint64_t mask, double& v) {
    v = std::bit_cast<double>(std::bit_cast<std::uint64_t>(v) & mask);
  };
  for (std::int32_t i = particles.first, last = particles.last; i < last; ++i) {
    const Vec3 xi = position[i];
    const double ri = radius[i];
    for (std::int32_t s = nl.offsets[i], end = nl.offsets[i + 1]; s < end; ++s) {
      const std::int32_t j = neighbor[s];
      const double rsum = ri + radius[j];
      const bool touching = !(norm2(xi - position[j]) >= rsum * rsum);  // as pairPass: NaN touches
      slot[count] = s;
      first[count] = i;
      count += touching;
      const std::uint64_t mask = -static_cast<std::uint64_t>(touching);
      keepIf(mask, shear[s].x);
      keepIf(mask, shear[s].y);
      keepIf(mask, shear[s].z);
      reaction_force[s] = {};
      reaction_torque[s] = {};
      if constexpr (Evaluator::resists_spin) nl.reaction_spin_resistance[s] = 0;
    }
  }
  batch.count = count;
}

template <class Evaluator>
void Simulation::pairPassInLanes(const IndexRange& particles) {
  ParticleArrays& p = particles_;
  NeighborList& nl = neighbors_;
  const Vec3 g = def_.gravity;
  constexpr bool resist = Evaluator::resists_spin;
  thread_local PairContactBatch batch_of_thread;
  PairContactBatch& batch = batch_of_thread;
  triagePairs<Evaluator>(particles, batch);
  const PairKernelInput in{&p,
                           &nl,
                           pair_coefficients_.data(),
                           static_cast<std::int32_t>(def_.materials.size()),
                           def_.dt,
                           resist,
                           std::is_same_v<typename Evaluator::CohesionModel, CohesionLinear>};
  evaluatePairContacts(batch, in, bodyLaneWidth());
  size_t k = 0;
  for (std::int32_t i = particles.first, last = particles.last; i < last; ++i) {
    Vec3 f = p.body[i] < 0 ? p.mass[i] * g : Vec3{};  // a clump's weight acts at its COM
    Vec3 t;
    double spin = 0;
    for (; k < batch.size() && batch.first[k] == i; ++k) {
      f += Vec3{batch.force[0][k], batch.force[1][k], batch.force[2][k]};
      t += Vec3{batch.torque[0][k], batch.torque[1][k], batch.torque[2][k]};
      if constexpr (resist) spin += batch.spin[k];
    }
    surfaceContacts<Evaluator>(i, f, t, spin);
    storeComponents(p.force[i], f);
    storeComponents(p.torque[i], t);
    if constexpr (resist) p.spin_resistance[i] = spin;
  }
}

// Reactions on the second particle of each pair, always in slot order.
template <bool kResist>
void Simulation::gatherPass(const IndexRange& particles) {
  ParticleArrays& p = particles_;
  const NeighborList& nl = neighbors_;
  for (std::int32_t j = particles.first, last = particles.last; j < last; ++j) {
    Vec3 f = p.force[j], t = p.torque[j];
    double spin = kResist ? p.spin_resistance[j] : 0.0;
    for (std::int32_t k = nl.reverse_offsets[j], end = nl.reverse_offsets[j + 1]; k < end; ++k) {
      const std::int32_t s = nl.reverse_slots[k];
      f += nl.reaction_force[s];
      t += nl.reaction_torque[s];
      if constexpr (kResist) spin += nl.reaction_spin_resistance[s];
    }
    storeComponents(p.force[j], f);
    storeComponents(p.torque[j], t);
    if constexpr (kResist) p.spin_resistance[j] = spin;
    // The particle's forces are complete: its final half kick needs nothing else, so it runs
    // here rather than in a loop (and a barrier) of its own.
    if (kick_in_gather_) kickParticle(j, f, t, kResist ? spin : 0.0);
  }
}

template <class Evaluator>
void Simulation::computeForcesWith() {
  const auto n = static_cast<std::int32_t>(particles_.size());
  const RangeBounds& ranges = threadRanges();
  const RangeBounds* body_ranges = bodies_.size() > 0 ? &bodyRanges() : nullptr;
  ChunkQueue pair_queue, gather_queue, body_queue, wall_queue;
  pair_queue.reset(ranges, kParticleChunk);
  gather_queue.reset(ranges, kParticleChunk);
  if (body_ranges) body_queue.reset(*body_ranges, body_lanes::kBodyChunk);
  prepareWallSums();
  wall_queue.reset(wall_sum_bounds_, 1);
  // One parallel region for all passes: the threads meet at the barriers between them instead
  // of being released and gathered again.
#pragma omp parallel num_threads(threads_) if (n >= kMinParallelParticles)
  {
    IndexRange chunk;
    for (ChunkCursor cursor(pair_queue, &split_, threads_); cursor.next(chunk);) {
      if constexpr (kPairLanesCover<Evaluator>)
        pairPassInLanes<Evaluator>(chunk);
      else
        pairPass<Evaluator>(chunk);
    }
#pragma omp barrier
    for (ChunkCursor cursor(gather_queue, &split_, threads_); cursor.next(chunk);)
      gatherPass<Evaluator::resists_spin>(chunk);
    // The walls' totals (the pair pass wrote every wall slot before the barrier).
    for (ChunkCursor cursor(wall_queue); cursor.next(chunk);) sumWallBlocks(chunk);
    // Clump bodies, once all their members' forces are complete.
    if (body_ranges) {
#pragma omp barrier
      for (ChunkCursor cursor(body_queue, &split_, threads_); cursor.next(chunk);)
        gatherBodyRange(chunk);
    }
  }  // omp parallel
}

// Inlined into the gather, its only caller (dense10k: the call per particle cost a few per cent).
[[gnu::always_inline]] inline void Simulation::kickParticle(std::int32_t i, const Vec3& force,
                                                           const Vec3& torque, double spin) {
  ParticleArrays& p = particles_;
  const double inv_m = p.inv_mass[i];
  if (inv_m == 0 || p.body[i] >= 0) return;  // frozen, or moved by its clump
  const double half = 0.5 * def_.dt;
  p.velocity[i] = p.velocity_half[i] + (half * inv_m) * force;
  Vec3 w = p.omega_half[i] + (half * p.inv_inertia[i]) * torque;
  applyRollingResistance(w, spin, p.inv_inertia[i], half);
  p.omega[i] = w;
}

void Simulation::drift() {
  ParticleArrays& p = particles_;
  const auto n = static_cast<std::int32_t>(p.size());
  const double dt = def_.dt, half = 0.5 * def_.dt;
  Vec3 lo, hi;
  blowUpBox(lo, hi);
  const double vmax2 = def_.max_speed * def_.max_speed;
  double max_disp2 = 0;
  std::int32_t bad = std::numeric_limits<std::int32_t>::max();
  const RangeBounds& ranges = threadRanges();
  const RangeBounds* body_ranges = bodies_.size() > 0 ? &bodyRanges() : nullptr;
  ChunkQueue particle_queue, body_queue;
  particle_queue.reset(ranges, kParticleChunk);
  if (body_ranges) body_queue.reset(*body_ranges, body_lanes::kBodyChunk);
#pragma omp parallel num_threads(threads_) reduction(max          \
                                                     : max_disp2) \
    reduction(min                                                 \
              : bad) if (n >= kMinParallelParticles)
  {
    IndexRange chunk;
    for (ChunkCursor cursor(particle_queue, &split_, threads_); cursor.next(chunk);)
      for (std::int32_t i = chunk.first, last = chunk.last; i < last; ++i) {
        const double inv_m = p.inv_mass[i];
        if (inv_m == 0 || p.body[i] >= 0) continue;  // frozen, or moved by its clump
        const Vec3 a = p.force[i] * inv_m;
        const Vec3 alpha = p.torque[i] * p.inv_inertia[i];
        const double inv_i = p.inv_inertia[i], spin = p.spin_resistance[i];
        const Vec3 vh = p.velocity[i] + half * a;
        Vec3 wh = p.omega[i] + half * alpha;
        applyRollingResistance(wh, spin, inv_i, half);
        const Vec3 x = p.position[i] + dt * vh;
        p.position[i] = x;
        p.velocity_half[i] = vh;
        p.omega_half[i] = wh;
        p.velocity[i] = vh + half * a;  // predicted full-step velocity for the contact law
        Vec3 w_pred = wh + half * alpha;
        applyRollingResistance(w_pred, spin, inv_i, half);
        p.omega[i] = w_pred;
        max_disp2 = std::max(max_disp2, norm2(x - p.reference_position[i]));
        const bool finite =
            std::isfinite(x.x + x.y + x.z + vh.x + vh.y + vh.z + wh.x + wh.y + wh.z);
        if (!finite || !inside(x, lo, hi) || norm2(vh) > vmax2) bad = std::min(bad, i);
      }
    // The bodies move their members, none of which the loop above touched.
    if (body_ranges)
      for (ChunkCursor cursor(body_queue, &split_, threads_); cursor.next(chunk);)
        driftBodyRange(chunk, max_disp2, bad);
  }
  max_displacement_ = std::sqrt(max_disp2);
  if (bad != std::numeric_limits<std::int32_t>::max()) {
    const Vec3& x = p.position[bad];
    const Vec3 v = halfStepVelocity(bad);
    const bool finite = std::isfinite(x.x + x.y + x.z + v.x + v.y + v.z);
    checkBlowUp(bad,
                !finite              ? kNotFinite
                : !inside(x, lo, hi) ? kOutsideDomain
                                     : kTooFast,
                step_ + 1);
  }
}

Vec3 Simulation::halfStepVelocity(std::int32_t i) const {
  const std::int32_t b = particles_.body[i];
  return b >= 0 ? bodies_.velocity_half[b] : particles_.velocity_half[i];
}

void Simulation::checkBlowUp(std::int32_t i, int reason, std::int64_t step) const {
  const ParticleArrays& p = particles_;
  std::ostringstream s;
  s.precision(6);
  s << "simulation blew up at step " << step << " (t = " << step * def_.dt << " s): particle "
    << p.id[i] << " at " << vecText(p.position[i]) << " m, velocity "
    << vecText(halfStepVelocity(i)) << " m/s ";
  switch (reason) {
    case kNotFinite:
      s << "is not finite (NaN or inf)";
      break;
    case kOutsideDomain:
      s << "left the domain " << vecText(def_.domain_min) << " - " << vecText(def_.domain_max)
        << " m";
      break;
    case kEnergyJump:
      s << "carries the most energy after the kinetic energy jumped from " << last_kinetic_energy_
        << " J to " << kineticEnergy() << " J within " << kEnergyCheckEvery << " steps";
      break;
    default:
      s << "exceeds max_speed " << def_.max_speed << " m/s";
      break;
  }
  s << "; reduce dt (suggested " << advice_.suggested_dt << " s) or check the walls and overlaps";
  throw SimulationError(s.str(), GT_CODE_LOCATION);
}

void Simulation::rebuildIfNeeded() {
  if (2 * max_displacement_ < skin_ && max_displacement_ + wall_displacement_ < skin_) return;
  rebuildLists();
  rebuildMemberLists();
  max_displacement_ = 0;
  wall_displacement_ = 0;
}

bool Simulation::removeDueSurfaces() {
  bool any = false;
  auto due = [&](double remove_at) {
    return remove_at > 0 && step_ >= removalStep(remove_at, def_.dt);
  };
  auto removeFrom = [&](auto& surfaces) {  // walls or meshes
    for (auto& w : surfaces)
      if (!w.removed && due(w.def.remove_at)) {
        w.removed = true;
        w.velocity = {};
        w.angular_velocity = {};
        any = true;
      }
  };
  removeFrom(walls_);
  removeFrom(meshes_);
  return any;
}

bool Simulation::listsStale() const {
  return particles_.size() > 0 && neighbors_.offsets.size() != particles_.size() + 1;
}

void Simulation::step() {
  // Particles or clumps added without particlesChanged(): listed now, instead of the passes
  // reading past the lists.
  if (listsStale()) particlesChanged();
  if (!def_.pours.empty()) pourIfDue();
  drift();
  double moved = 0;
  for (auto& w : walls_)
    if (!w.removed) moved = std::max(moved, advanceWall(w, time_, def_.dt, wall_reach_));
  for (auto& m : meshes_)
    if (!m.removed) moved = std::max(moved, advanceMeshWall(m, time_, def_.dt));
  wall_displacement_ += moved;
  ++step_;
  time_ = static_cast<double>(step_) * def_.dt;
  // Surfaces removed or particles deleted: the lists are rebuilt without them (deleteLeaving
  // rebuilds on its own).
  const bool surfaces_removed = removeDueSurfaces();
  const bool deleted = deleteLeaving();
  if (surfaces_removed && !deleted && particles_.size() > 0) {
    rebuildLists();
    rebuildMemberLists();
    max_displacement_ = 0;
    wall_displacement_ = 0;
  } else if (!deleted && particles_.size() > 0) {
    rebuildIfNeeded();
  }
  kick_in_gather_ =
      true;  // the final half kick of every sphere and body happens in the gather passes
  computeForces();
  kick_in_gather_ = false;
  if (threads_ > 1) {
    split_.stepTimed();
    if (step_ % kRebalanceEvery == 0) split_.rebalance(kRebalanceTolerance, kRebalanceEvery / 2);
  }
  recordWalls();
  if (step_ % kEnergyCheckEvery == 0) checkEnergy();
}

void Simulation::checkEnergy() {
  const double e = kineticEnergy();
  // What gravity and the walls could add over the interval: every particle falling across the
  // domain or moving at the fastest wall speed.
  double total_mass = 0, wall_speed = 0;
  for (size_t i = 0; i < particles_.size(); ++i)
    if (particles_.inv_mass[i] > 0) total_mass += particles_.mass[i];
  for (const auto& w : walls_)
    wall_speed = std::max(wall_speed, norm(w.velocity) + norm(w.angular_velocity) * wall_reach_);
  // Floor: every particle at 0.1 m/s, so that a bed at rest with numerical jitter never trips it.
  const double supply = total_mass * (norm(def_.gravity) * (def_.domain_max.z - def_.domain_min.z) +
                                      wall_speed * wall_speed + 0.5 * 0.1 * 0.1);
  const bool jumped =
      last_kinetic_energy_ >= 0 && e > kEnergyJumpFactor * (last_kinetic_energy_ + supply);
  if (jumped) {
    std::int32_t worst = 0;
    double worst_e = -1;
    for (size_t i = 0; i < particles_.size(); ++i) {
      const double ei =
          particles_.inv_mass[i] > 0 ? particles_.mass[i] * norm2(particles_.velocity[i]) : 0;
      if (ei > worst_e) {
        worst_e = ei;
        worst = static_cast<std::int32_t>(i);
      }
    }
    checkBlowUp(worst, kEnergyJump, step_);
  }
  last_kinetic_energy_ = e;
}

// Blocks of kWallSumBlock contact slots (wall slots first, then mesh rows) each summed per wall
// on the threads, and the blocks' sums added in block order: the same totals for any thread
// count, and no serial pass over every slot (1.3 % of settle10k's time on two threads). Small
// enough that the determinism test's box has several blocks.
constexpr std::int32_t kWallSumBlock = 64;

namespace {

// Adds the forces and torques of contact entries [first, last) to their walls' sums: entry e
// belongs to wall `first_wall + owner[e]`.
void addWallEntries(const std::vector<std::int32_t>& owner, const std::vector<Vec3>& force,
                    const std::vector<Vec3>& torque, size_t first_wall, std::int32_t first,
                    std::int32_t last, Vec3* force_sum, Vec3* torque_sum) {
  for (std::int32_t e = first; e < last; ++e) {
    force_sum[first_wall + owner[e]] += force[e];
    torque_sum[first_wall + owner[e]] += torque[e];
  }
}

}  // namespace

void Simulation::prepareWallSums() {
  const NeighborList& nl = neighbors_;
  const auto slots = static_cast<std::int32_t>(nl.wall_index.size());
  const auto rows = static_cast<std::int32_t>(nl.mesh_row_mesh.size());
  wall_sum_blocks_ = wall_history_.empty() ? 0
                                           : (slots + kWallSumBlock - 1) / kWallSumBlock +
                                                 (rows + kWallSumBlock - 1) / kWallSumBlock;
  wall_sum_bounds_ = {0, wall_sum_blocks_};
  const size_t entries = static_cast<size_t>(wall_sum_blocks_) * wall_history_.size();
  wall_block_force_.resize(entries);
  wall_block_torque_.resize(entries);
}

void Simulation::sumWallBlocks(const IndexRange& blocks) {
  const NeighborList& nl = neighbors_;
  const size_t nw = wall_history_.size();
  const auto slots = static_cast<std::int32_t>(nl.wall_index.size());
  const auto rows = static_cast<std::int32_t>(nl.mesh_row_mesh.size());
  const std::int32_t slot_blocks = (slots + kWallSumBlock - 1) / kWallSumBlock;
  for (std::int32_t b = blocks.first; b < blocks.last; ++b) {
    Vec3* force = &wall_block_force_[b * nw];
    Vec3* torque = &wall_block_torque_[b * nw];
    std::fill(force, force + nw, Vec3{});
    std::fill(torque, torque + nw, Vec3{});
    if (b < slot_blocks) {
      const std::int32_t s = b * kWallSumBlock;
      addWallEntries(nl.wall_index, nl.wall_force, nl.wall_torque, 0, s,
                     std::min(slots, s + kWallSumBlock), force, torque);
    } else {  // mesh rows: the meshes follow the walls in the histories
      const std::int32_t r = (b - slot_blocks) * kWallSumBlock;
      addWallEntries(nl.mesh_row_mesh, nl.mesh_force, nl.mesh_torque, walls_.size(), r,
                     std::min(rows, r + kWallSumBlock), force, torque);
    }
  }
}

void Simulation::recordWalls() {
  if (wall_history_.empty()) return;
  std::vector<Vec3>& force = wall_force_step_;
  std::vector<Vec3>& torque = wall_torque_step_;
  const size_t nw = wall_history_.size();
  force.assign(nw, Vec3{});
  torque.assign(nw, Vec3{});
  for (size_t b = 0; b < static_cast<size_t>(wall_sum_blocks_); ++b)
    for (size_t w = 0; w < nw; ++w) {
      force[w] += wall_block_force_[b * nw + w];
      torque[w] += wall_block_torque_[b * nw + w];
    }
  const bool mean = def_.wall_force_sampling == WallForceSampling::mean;
  for (size_t w = 0; w < wall_history_.size(); ++w) {
    if (mean) {
      wall_force_accum_[w] += force[w];
      wall_torque_accum_[w] += torque[w];
    } else {
      wall_force_accum_[w] = force[w];
      wall_torque_accum_[w] = torque[w];
    }
  }
  ++wall_accum_steps_;
  if (time_ + 0.5 * def_.dt < next_wall_record_) return;
  const double scale = mean ? 1.0 / wall_accum_steps_ : 1.0;
  for (size_t w = 0; w < wall_history_.size(); ++w) {
    wall_history_[w].time.push_back(time_);
    wall_history_[w].force.push_back(wall_force_accum_[w] * scale);
    wall_history_[w].torque.push_back(wall_torque_accum_[w] * scale);
    wall_force_accum_[w] = {};
    wall_torque_accum_[w] = {};
  }
  wall_accum_steps_ = 0;
  next_wall_record_ += def_.wall_record_interval;
}

bool Simulation::atRest() const {
  return def_.rest_kinetic_energy > 0 && time_ >= def_.rest_min_time &&
         kineticEnergy() < def_.rest_kinetic_energy;
}

void Simulation::run(double until, const std::function<void(const Simulation&)>& progress,
                     std::int64_t progress_every) {
  while (time_ + 0.5 * def_.dt < until) {
    step();
    if (progress && step_ % progress_every == 0) progress(*this);
    if (def_.rest_kinetic_energy > 0 && step_ % 100 == 0 && atRest()) break;
  }
  if (progress) progress(*this);
}

double Simulation::kineticEnergy() const {
  const ParticleArrays& p = particles_;
  double e = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.inv_mass[i] == 0 || p.body[i] >= 0) continue;
    e += 0.5 * p.mass[i] * norm2(p.velocity[i]) + 0.5 * norm2(p.omega[i]) / p.inv_inertia[i];
  }
  const ClumpBodies& b = bodies_;
  for (size_t k = 0; k < b.size(); ++k)
    e += 0.5 * b.mass[k] * norm2(b.velocity[k]) +
         kineticEnergyOfSpin(b.angular_momentum[k], b.inv_inertia[k]);
  return e;
}

Snapshot Simulation::snapshot() const {
  const ParticleArrays& p = particles_;
  std::vector<size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return p.id[a] < p.id[b]; });
  Snapshot s;
  s.time = time_;
  const ClumpBodies& B = bodies_;
  for (size_t k : order) {
    s.id.push_back(p.id[k]);
    s.position.push_back(p.position[k]);
    if (const std::int32_t b = p.body[k]; b >= 0) {
      // A member moves with its body (between steps it holds the drift's predicted velocity).
      s.velocity.push_back(B.velocity[b] + cross(B.omega[b], p.position[k] - B.position[b]));
      s.omega.push_back(B.omega[b]);
    } else {
      s.velocity.push_back(p.velocity[k]);
      s.omega.push_back(p.omega[k]);
    }
    s.radius.push_back(p.radius[k]);
    s.material.push_back(p.material[k]);
  }
  return s;
}

namespace {

// The entries of a column array, entry by entry (as when the bodies were stored so: the same
// state gives the same hash).
template <class Record>
void addEntries(StateHash& h, const ColumnArray<Record>& a) {
  for (size_t k = 0; k < a.size(); ++k) {
    const Record r = a[k];
    h.addBytes(&r, sizeof r);
  }
}

}  // namespace

StateHash Simulation::stateHash() const {
  const Snapshot s = snapshot();
  StateHash h;
  h.addBytes(s.position.data(), s.position.size() * sizeof(Vec3));
  h.addBytes(s.velocity.data(), s.velocity.size() * sizeof(Vec3));
  h.addBytes(s.omega.data(), s.omega.size() * sizeof(Vec3));
  addEntries(h, bodies_.orientation);
  addEntries(h, bodies_.angular_momentum);
  return h;
}

size_t Simulation::contactCount() const {
  if (listsStale())
    throw std::logic_error(
        "contactCount(): particles or clumps were added since the lists were last built; call "
        "particlesChanged() first");
  const ParticleArrays& p = particles_;
  const NeighborList& nl = neighbors_;
  size_t count = 0;
  for (size_t i = 0; i < p.size(); ++i)
    for (std::int32_t s = nl.offsets[i]; s < nl.offsets[i + 1]; ++s) {
      const std::int32_t j = nl.neighbor[s];
      const double rsum = p.radius[i] + p.radius[j];
      if (norm2(p.position[i] - p.position[j]) < rsum * rsum) ++count;
    }
  return count;
}

}  // namespace graintwin::sim
