// Walls as polygon meshes for viewing (VTK): planes as the polygon where they cut the domain
// box, disks and annuli as polygons and rings, cylinders as their mantle.
#pragma once

#include <cstdint>
#include <vector>

#include "graintwin/sim/mesh_wall.h"
#include "graintwin/sim/wall.h"

namespace graintwin::sim {

struct PolyMesh {
  std::vector<Vec3> points;                      // m
  std::vector<std::vector<std::int64_t>> polys;  // point indices, counter-clockwise
  std::vector<std::int32_t> wall;                // per polygon: index of its wall
};

// Segments used for circles.
inline constexpr int kCircleSegments = 64;

// Appends `wall`'s surface to `mesh`, tagged `index`. A plane is clipped to the box
// [lo, hi] [m]; a plane that misses the box adds nothing.
void appendWallMesh(const WallDef& wall, std::int32_t index, const Vec3& lo, const Vec3& hi,
                    PolyMesh& mesh);

// Appends a triangle-mesh wall's triangles in its current pose (world frame), tagged `index`.
void appendMeshWall(const MeshWallState& mesh, std::int32_t index, PolyMesh& out);

// The polygon where the plane through `point` with unit `normal` cuts the box [lo, hi]
// (empty when it misses), ordered around the normal.
std::vector<Vec3> clipPlaneToBox(const Vec3& point, const Vec3& normal, const Vec3& lo,
                                 const Vec3& hi);

}  // namespace graintwin::sim
