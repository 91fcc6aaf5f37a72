// Triangle-mesh walls: an STL surface moving rigidly like any wall (translation and rotation
// about a pivot, piecewise-constant velocity segments). Contacts are found per particle among
// the triangles listed at the last neighbour-list build, each surface feature counted once
// (sphere_mesh_contact.h), and use the same contact law as analytic walls.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "graintwin/sim/mesh/mesh_grid.h"
#include "graintwin/sim/mesh/triangle_mesh.h"
#include "graintwin/sim/quaternion.h"
#include "graintwin/sim/wall.h"

namespace graintwin::sim {

struct MeshWallDef {
  std::string name;                          // used in outputs
  std::string material;                      // name of a MaterialDef
  std::shared_ptr<const TriangleMesh> mesh;  // in its own frame, m
  std::string source;                        // where it came from (file), for outputs
  Vec3 translation;                          // m, mesh frame origin in the world at t = 0
  Quaternion orientation;                    // mesh frame -> world at t = 0
  std::vector<MotionSegmentDef> motion;      // empty: fixed; pivots in world coordinates
  double remove_at = 0;  // s, > 0: removed at the step nearest this time (WallDef::remove_at)
};

struct MeshWallState {
  MeshWallDef def;
  std::shared_ptr<const MeshGrid> grid;  // candidate search in the mesh frame
  Vec3 translation;        // m, current mesh-frame origin in the world
  Quaternion orientation;  // current mesh frame -> world
  Vec3 velocity;           // m/s, over the current step
  Vec3 angular_velocity;   // rad/s, over the current step
  Vec3 pivot;              // m, current rotation pivot
  Vec3 moved;              // m, accumulated translation of the motion (moves the pivots)
  double reach = 0;        // m, largest distance of a vertex from the mesh-frame origin
  bool removed = false;    // taken out of the scene (remove_at reached)

  Vec3 toMesh(const Vec3& world) const { return orientation.rotateInverse(world - translation); }
  Vec3 toWorld(const Vec3& local) const { return orientation.rotate(local) + translation; }
  Vec3 velocityAt(const Vec3& world) const { return velocity + cross(angular_velocity, world - pivot); }
};

MeshWallState makeMeshWallState(const MeshWallDef& def);

// Moves the mesh over [t, t + dt] with the segment active at the step's midpoint; returns how
// far any point of its surface moved [m].
double advanceMeshWall(MeshWallState& mesh, double t, double dt);

// Contacts per particle-mesh pair keep their history in this many slots, matched from step to
// step by the direction of the contact normal.
inline constexpr int kMeshContactSlots = 4;

}  // namespace graintwin::sim
