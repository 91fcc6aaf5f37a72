// Insertion "pack" (pack_insertion.h).
#include "pack_insertion.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include "graintwin/sim/mesh/sphere_mesh_contact.h"

namespace graintwin::sim {

namespace {

// Splits of the first cells: down to 1/128 of their edge.
constexpr int kMaxDepth = 7;
// Live cells allowed per sphere to place (and a floor): a split that would hold more waits, and
// the passes go on at the depth reached.
constexpr double kCellsPerSphere = 64;
constexpr double kMinCellBudget = 1e6;

using Cell = std::array<std::int32_t, 3>;  // index at the current depth

// Whether the mesh's surface comes closer than `radius` [m] to `world`.
bool meshWithin(const MeshWallState& mesh, const Vec3& world, double radius) {
  if (radius <= 0) return false;
  thread_local std::vector<std::int32_t> candidates;
  const Vec3 x = mesh.toMesh(world);
  mesh.grid->candidates(x, radius, candidates);
  MeshContact contact[kMeshContactSlots];
  return sphereMeshContacts(*mesh.def.mesh, candidates.data(), static_cast<int>(candidates.size()),
                            x, radius, contact, kMeshContactSlots) > 0;
}

// A wall or mesh surface closer than `radius` [m] to x (removed ones count for nothing).
bool surfaceWithin(const PackScene& scene, const Vec3& x, double radius) {
  if (radius <= 0) return false;
  for (const WallState& w : *scene.walls) {
    Vec3 normal;
    double distance;
    if (!w.removed && wallDistance(w.def, x, radius, normal, distance) && distance < radius)
      return true;
  }
  for (const MeshWallState& m : *scene.meshes)
    if (!m.removed && meshWithin(m, x, radius)) return true;
  return false;
}

// The box of centres that keep a sphere of radius r wholly in the region (world frame).
Aabb centreBox(const PackScene& scene, double r) {
  const PourDef& pour = *scene.pour;
  if (pour.region == PourRegion::box)
    return {pour.region_min + Vec3{r, r, r}, pour.region_max - Vec3{r, r, r}};
  if (pour.region == PourRegion::cylinder) {
    const double a = pour.radius - r;
    return {pour.center + Vec3{-a, -a, r}, pour.center + Vec3{a, a, pour.height - r}};
  }
  const Aabb& b = scene.region_mesh->def.mesh->bounds();
  constexpr double inf = std::numeric_limits<double>::infinity();
  Aabb world{{inf, inf, inf}, {-inf, -inf, -inf}};
  for (int c = 0; c < 8; ++c) {
    const Vec3 corner{c & 1 ? b.hi.x : b.lo.x, c & 2 ? b.hi.y : b.lo.y, c & 4 ? b.hi.z : b.lo.z};
    const Vec3 x = scene.region_mesh->toWorld(corner);
    world.lo = {std::min(world.lo.x, x.x), std::min(world.lo.y, x.y), std::min(world.lo.z, x.z)};
    world.hi = {std::max(world.hi.x, x.x), std::max(world.hi.y, x.y), std::max(world.hi.z, x.z)};
  }
  return {world.lo + Vec3{r, r, r}, world.hi - Vec3{r, r, r}};
}

// Whether a sphere of radius r at x lies wholly inside the region.
bool insideRegion(const PackScene& scene, const Vec3& x, double r) {
  const PourDef& pour = *scene.pour;
  if (pour.region == PourRegion::mesh) return insideOfMesh(*scene.region_mesh, x, r);
  const Aabb box = centreBox(scene, r);
  const bool in_box = x.x >= box.lo.x && x.x <= box.hi.x && x.y >= box.lo.y && x.y <= box.hi.y &&
                      x.z >= box.lo.z && x.z <= box.hi.z;
  if (pour.region == PourRegion::box || !in_box) return in_box;
  return std::hypot(x.x - pour.center.x, x.y - pour.center.y) <= pour.radius - r;
}

// Whether no point within `half_diagonal` [m] of x can take a centre of radius r: outside the
// region, or within reach of a wall, a mesh or one sphere everywhere.
bool deadCell(const PackScene& scene, const ObstacleGrid& obstacles, const Vec3& c,
              double half_diagonal, double r) {
  const PourDef& pour = *scene.pour;
  if (pour.region == PourRegion::mesh) {
    if (!insideMesh(*scene.region_mesh->def.mesh, scene.region_mesh->toMesh(c)) &&
        !meshWithin(*scene.region_mesh, c, half_diagonal))
      return true;
  } else {
    const Aabb box = centreBox(scene, r);
    const double h = half_diagonal;
    if (c.x + h < box.lo.x || c.x - h > box.hi.x || c.y + h < box.lo.y || c.y - h > box.hi.y ||
        c.z + h < box.lo.z || c.z - h > box.hi.z)
      return true;
    if (pour.region == PourRegion::cylinder &&
        std::hypot(c.x - pour.center.x, c.y - pour.center.y) - h > pour.radius - r)
      return true;
  }
  return obstacles.within(c, r - half_diagonal) || surfaceWithin(scene, c, r - half_diagonal);
}

// Live cells at one depth of the subdivision of the box from `origin`.
struct CellSet {
  Vec3 origin;
  double edge = 0;  // m
  int depth = 0;
  std::vector<Cell> live;

  Vec3 corner(const Cell& c) const {
    return origin + edge * Vec3{double(c[0]), double(c[1]), double(c[2])};
  }
  Vec3 centre(const Cell& c) const { return corner(c) + 0.5 * edge * Vec3{1, 1, 1}; }
  double halfDiagonal() const { return 0.5 * std::sqrt(3.0) * edge; }
};

class Packer {
 public:
  Packer(const PackScene& scene, ObstacleGrid& obstacles, double r_min, size_t count)
      : scene_(scene),
        obstacles_(obstacles),
        r_min_(r_min),
        budget_(std::max(kMinCellBudget, kCellsPerSphere * static_cast<double>(count))) {
    const Aabb box = centreBox(scene, r_min);
    // A sphere centred in a cell excludes all of it: half-diagonal just below r_min.
    cells_.edge = 2 * r_min / std::sqrt(3.0) * (1 - 1e-9);
    cells_.origin = box.lo;
    const Vec3 extent = box.hi - box.lo;
    if (!(extent.x >= 0 && extent.y >= 0 && extent.z >= 0)) return;  // no room for any centre
    auto count_of = [&](double e) {
      return Vec3{std::floor(extent.x / e) + 1, std::floor(extent.y / e) + 1,
                  std::floor(extent.z / e) + 1};
    };
    // Coarser first cells for a vast region: correct still (cells die later), only slower.
    while (count_of(cells_.edge).x * count_of(cells_.edge).y * count_of(cells_.edge).z > budget_)
      cells_.edge *= 1.25;
    const Vec3 n = count_of(cells_.edge);
    for (std::int32_t z = 0; z < static_cast<std::int32_t>(n.z); ++z)
      for (std::int32_t y = 0; y < static_cast<std::int32_t>(n.y); ++y)
        for (std::int32_t x = 0; x < static_cast<std::int32_t>(n.x); ++x)
          if (!dead(cells_.centre({x, y, z}))) cells_.live.push_back({x, y, z});
  }

  bool full() const { return cells_.live.empty(); }
  size_t liveCells() const { return cells_.live.size(); }

  // One draw for a sphere of radius r: its centre, if it found room.
  bool draw(double r, Random& random, Vec3& x) {
    const size_t n = cells_.live.size();
    const size_t k =
        std::min(n - 1, static_cast<size_t>(random.uniform() * static_cast<double>(n)));
    const Vec3 lo = cells_.corner(cells_.live[k]);
    x = lo + cells_.edge * Vec3{random.uniform(), random.uniform(), random.uniform()};
    if (insideRegion(scene_, x, r) && !obstacles_.overlaps(x, r) && !surfaceWithin(scene_, x, r)) {
      obstacles_.add(x, r);
      return true;
    }
    if (dead(cells_.centre(cells_.live[k]))) {
      cells_.live[k] = cells_.live.back();
      cells_.live.pop_back();
    }
    return false;
  }

  // Splits the live cells in eight, dropping the dead children; false at the deepest level or
  // over the cell budget (then the passes go on with the cells as they are).
  bool split() {
    if (cells_.depth >= kMaxDepth || 8.0 * static_cast<double>(cells_.live.size()) > budget_)
      return false;
    CellSet finer;
    finer.origin = cells_.origin;
    finer.edge = 0.5 * cells_.edge;
    finer.depth = cells_.depth + 1;
    for (const Cell& c : cells_.live)
      for (int q = 0; q < 8; ++q) {
        const Cell child{2 * c[0] + (q & 1), 2 * c[1] + ((q >> 1) & 1), 2 * c[2] + ((q >> 2) & 1)};
        if (!deadIn(finer, child)) finer.live.push_back(child);
      }
    cells_ = std::move(finer);
    return true;
  }

 private:
  bool dead(const Vec3& centre) const {
    return deadCell(scene_, obstacles_, centre, cells_.halfDiagonal(), r_min_);
  }
  bool deadIn(const CellSet& set, const Cell& c) const {
    return deadCell(scene_, obstacles_, set.centre(c), set.halfDiagonal(), r_min_);
  }

  const PackScene& scene_;
  ObstacleGrid& obstacles_;
  double r_min_;
  double budget_;
  CellSet cells_;
};

}  // namespace

PackResult packCentres(const PackScene& scene, const std::vector<double>& radii,
                       ObstacleGrid& obstacles, Random& random) {
  PackResult result;
  result.centre.assign(radii.size(), Vec3{});
  result.placed.assign(radii.size(), 0);
  if (radii.empty()) return result;
  const double r_min = *std::min_element(radii.begin(), radii.end());
  // The largest first (in draw order among equals): they find room while there is plenty, and
  // the last ones to place are the smallest, for which a dead cell is dead for good.
  std::vector<size_t> order(radii.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return radii[a] > radii[b]; });
  Packer packer(scene, obstacles, r_min, radii.size());
  size_t next = 0;
  while (next < order.size() && !packer.full()) {
    // One pass: as many draws as live cells.
    const size_t draws = packer.liveCells();
    size_t placed = 0, failures_of_next = 0;
    for (size_t d = 0; d < draws && next < order.size() && !packer.full(); ++d) {
      const size_t k = order[next];
      if (packer.draw(radii[k], random, result.centre[k])) {
        result.placed[k] = 1;
        ++next;
        ++placed;
        failures_of_next = 0;
      } else if (++failures_of_next >= draws && radii[k] > r_min) {
        ++next;  // a larger sphere that found no room in a whole pass: left out
        failures_of_next = 0;
      }
    }
    if (next >= order.size() || packer.full()) break;
    if (!packer.split() && placed == 0) break;  // full, to the finest cells
  }
  return result;
}

}  // namespace graintwin::sim
