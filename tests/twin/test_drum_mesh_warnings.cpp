// A drum rig's STL mesh wall is read with a report, and its warnings reach the user as for a
// [[mesh]] of a scene (sim::printStlWarnings): "warning: FILE (mesh 'drum_mesh'): ...".
#include <unistd.h>

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "graintwin/sim/rigs/drum_run.h"
#include "graintwin/sim/rigs/rig_file.h"

using namespace graintwin;
using namespace graintwin::sim::rigs;
namespace fs = std::filesystem;

namespace {

const std::string kRoot = GRAINTWIN_SOURCE_DIR;

// The bundled binary drum mesh with one zero-area facet (three equal corners) appended.
std::string drumMeshWithSliver() {
  std::ifstream in(kRoot + "/datasets/meshes/drum-84mm.stl", std::ios::binary);
  std::ostringstream buf;
  buf << in.rdbuf();
  std::string bytes = buf.str();
  REQUIRE(bytes.size() > 84);
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  REQUIRE(bytes.size() == 84 + 50 * std::size_t(count));
  ++count;
  std::memcpy(bytes.data() + 80, &count, 4);
  const float facet[12] = {0, 0, 1, 42, 0, 20, 42, 0, 20, 42, 0, 20};  // normal, 3 corners (mm)
  bytes.append(reinterpret_cast<const char*>(facet), sizeof facet);
  bytes.append(2, '\0');  // attribute byte count
  const fs::path path =
      fs::temp_directory_path() / ("graintwin_drum_sliver_" + std::to_string(::getpid()) + ".stl");
  std::ofstream(path, std::ios::binary) << bytes;
  return path.string();
}

// What building the drum scene printed on stderr.
std::string sceneWarnings(const std::vector<std::string>& overrides) {
  const auto in =
      loadRigInputs(kRoot + "/datasets/rigs/drum-84mm.toml",
                    kRoot + "/datasets/materials/washed-coal-dry.toml", overrides, readDrumRig);
  std::ostringstream err;
  auto* old = std::cerr.rdbuf(err.rdbuf());
  try {
    buildDrumScene(in.rig, in.material);
  } catch (...) {
    std::cerr.rdbuf(old);
    throw;
  }
  std::cerr.rdbuf(old);
  return err.str();
}

}  // namespace

TEST_CASE("a drum rig's mesh warnings are printed", "[twin][drum][mesh]") {
  const std::string stl = drumMeshWithSliver();
  const std::string err = sceneWarnings({"drum.wall=mesh", "drum.mesh_file=" + stl});
  CHECK_THAT(err, Catch::Contains("warning: " + stl +
                                  " (mesh 'drum_mesh'): dropped degenerate "
                                  "(zero-area) facet at"));
  // The bundled mesh is clean: nothing printed.
  CHECK(sceneWarnings({"drum.wall=mesh"}).empty());
  fs::remove(stl);
}
