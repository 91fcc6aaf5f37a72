// Pouring: insertion events that place particles or clumps in a region without overlaps.
#include <cmath>
#include <numbers>
#include <sstream>
#include <unordered_map>

#include "graintwin/core/error.h"
#include "graintwin/sim/simulation.h"
#include "obstacle_grid.h"
#include "pack_insertion.h"

namespace graintwin::sim {

// Whether `x` (mesh frame) lies inside the closed mesh: the parity of the crossings of a ray in
// a direction no mesh axis or facet of a generated shape lines up with (Moller-Trumbore).
bool insideMesh(const TriangleMesh& mesh, const Vec3& x) {
  const Vec3 dir = normalizedOrZero(Vec3{0.5773, 0.5774, 0.5775} + Vec3{1e-3, -2e-3, 0});
  int crossings = 0;
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    const auto& tri = mesh.triangle(static_cast<std::int32_t>(t));
    const Vec3 a = mesh.vertex(tri[0]), e1 = mesh.vertex(tri[1]) - a, e2 = mesh.vertex(tri[2]) - a;
    const Vec3 p = cross(dir, e2);
    const double det = dot(e1, p);
    if (std::abs(det) < 1e-30) continue;
    const double inv = 1.0 / det;
    const Vec3 s = x - a;
    const double u = dot(s, p) * inv;
    if (u < 0 || u > 1) continue;
    const Vec3 q = cross(s, e1);
    const double v = dot(dir, q) * inv;
    if (v < 0 || u + v > 1) continue;
    if (dot(e2, q) * inv > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

namespace {

Vec3 randomPoint(const PourDef& pour, Random& random, const MeshWallState* mesh) {
  if (mesh) {
    // Uniform in the mesh's world bounding box (corners of its mesh-frame box, transformed).
    const Aabb& b = mesh->def.mesh->bounds();
    const Vec3 local{random.uniform(b.lo.x, b.hi.x), random.uniform(b.lo.y, b.hi.y), random.uniform(b.lo.z, b.hi.z)};
    return mesh->toWorld(local);
  }
  if (pour.region == PourRegion::box)
    return {random.uniform(pour.region_min.x, pour.region_max.x),
            random.uniform(pour.region_min.y, pour.region_max.y),
            random.uniform(pour.region_min.z, pour.region_max.z)};
  // Uniform in the disk: radius from the square root of a uniform draw.
  const double r = pour.radius * std::sqrt(random.uniform());
  const double a = 2 * std::numbers::pi * random.uniform();
  return pour.center + Vec3{r * std::cos(a), r * std::sin(a), random.uniform(0, pour.height)};
}

bool nearRegion(const PourDef& pour, const Vec3& x, double margin, const MeshWallState* mesh) {
  if (mesh) {
    const Vec3 l = mesh->toMesh(x);
    const Aabb& b = mesh->def.mesh->bounds();
    return l.x > b.lo.x - margin && l.x < b.hi.x + margin && l.y > b.lo.y - margin &&
           l.y < b.hi.y + margin && l.z > b.lo.z - margin && l.z < b.hi.z + margin;
  }
  if (pour.region == PourRegion::box)
    return x.x > pour.region_min.x - margin && x.x < pour.region_max.x + margin &&
           x.y > pour.region_min.y - margin && x.y < pour.region_max.y + margin &&
           x.z > pour.region_min.z - margin && x.z < pour.region_max.z + margin;
  const Vec3 d = x - pour.center;
  return d.z > -margin && d.z < pour.height + margin &&
         std::hypot(d.x, d.y) < pour.radius + margin;
}

}  // namespace

bool insideOfMesh(const MeshWallState& mesh, const Vec3& world, double clearance) {
  const Vec3 x = mesh.toMesh(world);
  if (!insideMesh(*mesh.def.mesh, x)) return false;
  std::vector<std::int32_t> candidates;
  mesh.grid->candidates(x, clearance, candidates);
  MeshContact contact[kMeshContactSlots];
  return sphereMeshContacts(*mesh.def.mesh, candidates.data(), static_cast<int>(candidates.size()), x,
                            clearance, contact, kMeshContactSlots) == 0;
}

void Simulation::pourIfDue() {
  bool added = false;
  for (size_t k = 0; k < def_.pours.size(); ++k) {
    PourState& state = pour_states_[k];
    const PourDef& pour = def_.pours[k];
    if (state.done || time_ + 0.5 * def_.dt < state.next_time) continue;
    size_t want = pour.count - state.inserted;
    if (pour.rate > 0) {
      state.carry += pour.rate * pour.interval;
      want = std::min(want, static_cast<size_t>(std::floor(state.carry)));
    }
    double placed_volume = 0;
    const size_t placed = insertPour(k, want, &placed_volume);
    if (pour.rate > 0) state.carry -= static_cast<double>(placed);
    if (pour.rate <= 0 && placed < want) {
      if (added || placed > 0) particlesChanged();  // a consistent state for the run's summary
      state.inserted += placed;                     // and its pours (pourOutcome: no room)
      state.carry = static_cast<double>(want - placed);
      if (pour.method == PourMethod::pack) refuseFullPack(k, placed, want, placed_volume);
      GT_INPUT_ERROR((InputLocation{"", 0, 0, "pour[" + std::to_string(k) + "].count"}),
                     "could place only " + std::to_string(placed) + " of " + std::to_string(want) +
                         " particles at once without overlaps; enlarge the region or pour at a rate");
    }
    state.inserted += placed;
    state.next_time += pour.interval;
    state.done = state.inserted >= pour.count;
    added = added || placed > 0;
  }
  if (added) particlesChanged();
}

void Simulation::refuseFullPack(size_t k, size_t placed, size_t want, double volume) const {
  const PourDef& pour = def_.pours[k];
  const MeshWallState* mesh = nullptr;
  for (const auto& m : meshes_)
    if (pour.region == PourRegion::mesh && m.def.name == pour.mesh) mesh = &m;
  std::ostringstream s;
  s.precision(4);
  s << "the region holds only " << placed << " of the " << want
    << " particles asked for (method \"pack\": it is full at solid fraction "
    << volume / pourRegionVolume(pour, mesh ? mesh->def.mesh.get() : nullptr)
    << "); enlarge the region or ask for fewer (count or solid_fraction)";
  GT_INPUT_ERROR((InputLocation{"", 0, 0,
                                "pour[" + std::to_string(k) +
                                    (pour.solid_fraction > 0 ? "].solid_fraction" : "].count")}),
                 s.str());
}

double pourRegionVolume(const PourDef& pour, const TriangleMesh* mesh) {
  if (pour.region == PourRegion::box) {
    const Vec3 e = pour.region_max - pour.region_min;
    return e.x * e.y * e.z;
  }
  if (pour.region == PourRegion::cylinder)
    return std::numbers::pi * pour.radius * pour.radius * pour.height;
  // Closed mesh: the divergence theorem over its triangles.
  double six_volume = 0;
  for (size_t t = 0; mesh && t < mesh->triangleCount(); ++t) {
    const auto& tri = mesh->triangle(static_cast<std::int32_t>(t));
    six_volume += dot(mesh->vertex(tri[0]), cross(mesh->vertex(tri[1]), mesh->vertex(tri[2])));
  }
  return std::abs(six_volume) / 6;
}

void Simulation::drawPackCounts() {
  // Sizes drawn to estimate a particle's mean volume (from a stream of their own: the pour's
  // sizes are drawn as for any pour); exact for one size.
  constexpr size_t kVolumeSample = 100000;
  for (size_t k = 0; k < def_.pours.size(); ++k) {
    PourDef& pour = def_.pours[k];
    if (pour.solid_fraction <= 0) continue;
    const TriangleMesh* mesh = nullptr;
    for (const auto& m : def_.meshes)
      if (pour.region == PourRegion::mesh && m.name == pour.mesh) mesh = m.mesh.get();
    Random sizes(def_.seed * 7919ull + k);
    const bool one_size = pour.size.kind == SizeDistributionDef::Kind::constant;
    const std::vector<double> radii = sampleRadii(pour.size, one_size ? 1 : kVolumeSample, sizes);
    double mean_volume = 0;
    for (double r : radii) mean_volume += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    mean_volume /= static_cast<double>(radii.size());
    const double target = pour.solid_fraction * pourRegionVolume(pour, mesh);
    pour.count = std::max<size_t>(1, static_cast<size_t>(std::llround(target / mean_volume)));
  }
}

const char* pourShortfallName(PourShortfall shortfall) {
  switch (shortfall) {
    case PourShortfall::none:
      return "none";
    case PourShortfall::no_room:
      return "no_room";
    case PourShortfall::unfinished:
      return "unfinished";
  }
  return "?";
}

PourOutcome pourOutcome(const PourDef& pour, const PourState& state) {
  PourOutcome o{pour.count, state.inserted, PourShortfall::none};
  // An event that places all it owes leaves less than one particle owed (carry < 1) or ends
  // the pour; one that finds no room for some keeps them owed (carry >= 1) for the next.
  if (!state.done && o.placed < o.requested)
    o.shortfall = state.carry >= 1 ? PourShortfall::no_room : PourShortfall::unfinished;
  return o;
}

size_t Simulation::insertPour(size_t k, size_t count, double* placed_volume) {
  if (count == 0) return 0;
  const PourDef& pour = def_.pours[k];
  Random& random = pour_random_[k];
  std::int32_t material = 0, shape = -1;
  for (size_t m = 0; m < def_.materials.size(); ++m)
    if (def_.materials[m].name == pour.material) material = static_cast<std::int32_t>(m);
  for (size_t s = 0; s < def_.shapes.size(); ++s)
    if (def_.shapes[s].name == pour.shape) shape = static_cast<std::int32_t>(s);
  // Sizes that found no room before go first, so crowding never biases the poured sizes small.
  std::vector<double>& pending = pour_pending_[k];
  std::vector<double> radii(pending.begin(), pending.begin() + std::min(pending.size(), count));
  pending.erase(pending.begin(), pending.begin() + static_cast<std::ptrdiff_t>(radii.size()));
  const std::vector<double> fresh = sampleRadii(pour.size, count - radii.size(), random);
  radii.insert(radii.end(), fresh.begin(), fresh.end());
  const double to_bounding =
      shape < 0 ? 1.0 : shape_properties_[shape].bounding_radius / shape_properties_[shape].equivalent_radius;
  const double largest = maxRadius(pour.size) * to_bounding;
  const MeshWallState* mesh = nullptr;
  if (pour.region == PourRegion::mesh)
    for (const auto& m : meshes_)
      if (m.def.name == pour.mesh) mesh = &m;

  double existing_max = 0;
  for (double r : particles_.radius) existing_max = std::max(existing_max, r);
  ObstacleGrid grid(2 * std::max(largest, existing_max));
  for (size_t i = 0; i < particles_.size(); ++i)
    if (nearRegion(pour, particles_.position[i], largest + existing_max, mesh))
      grid.add(particles_.position[i], particles_.radius[i]);

  std::int64_t next_id = next_particle_id_;
  size_t placed = 0;
  std::vector<double> unplaced;
  auto add = [&](const Vec3& x, double radius) {
    const double j = pour.velocity_jitter;
    const Vec3 v =
        pour.velocity + Vec3{random.uniform(-j, j), random.uniform(-j, j), random.uniform(-j, j)};
    if (shape < 0) {
      particles_.add(next_id++, x, v, {}, radius, def_.materials[material].density, material,
                     false);
      particles_.force.back() = particles_.mass.back() * def_.gravity;
    } else {
      const double factor = radius / shape_properties_[shape].equivalent_radius;
      addClump(shape, factor, material, x, randomOrientation(random), v, {}, next_id);
    }
    ++placed;
    if (placed_volume) *placed_volume += 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  };
  if (pour.method == PourMethod::pack) {
    std::vector<double> bounding(count);
    for (size_t n = 0; n < count; ++n) bounding[n] = radii[n] * to_bounding;
    const PackResult pack =
        packCentres(PackScene{&pour, mesh, &walls_, &meshes_}, bounding, grid, random);
    for (size_t n = 0; n < count; ++n)
      if (pack.placed[n])
        add(pack.centre[n], radii[n]);
      else
        unplaced.push_back(radii[n]);
  }
  for (size_t n = 0; n < count && pour.method == PourMethod::attempts; ++n) {
    const double rb = radii[n] * to_bounding;
    bool done = false;
    for (int attempt = 0; attempt < pour.attempts && !done; ++attempt) {
      const Vec3 x = randomPoint(pour, random, mesh);
      if (grid.overlaps(x, rb)) continue;
      if (mesh && !insideOfMesh(*mesh, x, rb)) continue;
      bool touches_wall = false;
      for (const auto& w : walls_) {
        if (w.removed) continue;
        Vec3 normal;
        double distance;
        if (wallDistance(w.def, x, rb, normal, distance) && distance < rb) touches_wall = true;
      }
      if (touches_wall) continue;
      add(x, radii[n]);
      grid.add(x, rb);
      done = true;
    }
    if (!done) unplaced.push_back(radii[n]);
  }
  pending.insert(pending.begin(), unplaced.begin(), unplaced.end());
  next_particle_id_ = next_id;
  return placed;
}

}  // namespace graintwin::sim
