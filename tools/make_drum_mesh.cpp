// Writes the synthetic drum of the mesh5k benchmark: a closed cylinder 84 mm across and 40 mm
// deep (axis z, from z = 0 to z = 40 mm), normals pointing inwards, as binary STL in mm.
// 64 facets around, 13 rings along, 2 rings per end disk: 2 x 64 x 13 + 2 x 64 x 3 = 2048
// triangles.
//   make_drum_mesh [output.stl]   (default datasets/meshes/drum-84mm.stl)
#include <cstdio>
#include <exception>
#include <string>

#include "graintwin/core/units.h"
#include "graintwin/sim/mesh/mesh_generators.h"
#include "graintwin/sim/mesh/stl.h"

int main(int argc, char** argv) {
  using namespace graintwin;
  const std::string path = argc > 1 ? argv[1] : "datasets/meshes/drum-84mm.stl";
  constexpr double kDiameter = 84 * units::mm, kDepth = 40 * units::mm;
  constexpr int kSegments = 64, kRings = 13, kCapRings = 2;
  try {
    const sim::TriangleMesh drum =
        sim::makeDrumMesh(0.5 * kDiameter, kDepth, kSegments, kRings, kCapRings, true);
    sim::writeStlBinary(path, drum, units::mm, "graintwin synthetic drum 84x40 mm, inward, mm");
    std::printf("%s: %zu triangles, %zu vertices, %zu edges (%lld boundary), units mm\n",
                path.c_str(), drum.triangleCount(), drum.vertices().size(), drum.edges().size(),
                static_cast<long long>(drum.boundaryEdgeCount()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_drum_mesh: %s\n", e.what());
    return 1;
  }
  return 0;
}
