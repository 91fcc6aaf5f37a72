// Private to sim: insertion "pack": spheres placed at random without overlaps, wholly inside a
// pour's region, sampling only where room is left, so that a region fills up to what random
// sequential placement can reach (a solid fraction of ~0.38 for equal spheres far from walls)
// with no attempt count to tune, and a region that is full says so.
//
// The region's bounding box is cut into cells small enough that a sphere centred in a cell
// excludes it whole. Centres are drawn uniformly in cells drawn uniformly from the live ones;
// a draw that fails kills its cell if no centre of the smallest radius can lie anywhere in it
// (excluded by one sphere, a wall, a mesh, or the region's boundary). After a pass of as many
// draws as there are live cells, the live cells are split in eight (the dead children dropped),
// down to 1/128 of the first edge; the region is full when a pass at that depth places nothing
// (or every cell is dead).
#pragma once

#include <cstdint>
#include <vector>

#include "graintwin/core/vec3.h"
#include "graintwin/sim/mesh_wall.h"
#include "graintwin/sim/pour.h"
#include "graintwin/sim/wall.h"
#include "obstacle_grid.h"

namespace graintwin::sim {

// Whether `x` (mesh frame) lies inside the closed mesh (pouring.cpp).
bool insideMesh(const TriangleMesh& mesh, const Vec3& x);
// Inside the mesh and clear of its surface by `clearance` [m] (pouring.cpp).
bool insideOfMesh(const MeshWallState& mesh, const Vec3& world, double clearance);

// What the pack insertion must keep clear of besides the spheres in its obstacle grid.
struct PackScene {
  const PourDef* pour = nullptr;
  const MeshWallState* region_mesh = nullptr;  // the region, for PourRegion::mesh
  const std::vector<WallState>* walls = nullptr;
  const std::vector<MeshWallState>* meshes = nullptr;
};

struct PackResult {
  std::vector<Vec3> centre;          // m, per sphere (where placed)
  std::vector<std::uint8_t> placed;  // per sphere: 1 if it found room
};

// Places spheres of radii `radii` [m], the largest first (a larger one that finds no room in a
// whole pass is left out and the next tried), adding each to `obstacles`.
PackResult packCentres(const PackScene& scene, const std::vector<double>& radii,
                       ObstacleGrid& obstacles, Random& random);

}  // namespace graintwin::sim
