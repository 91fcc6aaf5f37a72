// Triangle meshes: STL reading and writing (round trips, units, located errors), welding,
// closest-point regions, sphere-mesh contacts (flat mesh = plane, shared edges and vertices
// counted once, concave creases, convex edges, cylinder chords) and the candidate grid.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "graintwin/core/error.h"
#include "graintwin/sim/mesh/closest_point.h"
#include "graintwin/sim/mesh/mesh_generators.h"
#include "graintwin/sim/mesh/mesh_grid.h"
#include "graintwin/sim/mesh/sphere_mesh_contact.h"
#include "graintwin/sim/mesh/stl.h"
#include "graintwin/sim/mesh/triangle_mesh.h"

using namespace graintwin;
using namespace graintwin::sim;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The 12 triangles of the unit cube [0, 1]^3 as a soup (36 corners), outward normals.
std::vector<Vec3> cubeSoup() {
  std::vector<Vec3> soup;
  const auto quad = [&](Vec3 a, Vec3 b, Vec3 c, Vec3 d) {  // counter-clockwise from outside
    soup.insert(soup.end(), {a, b, c, a, c, d});
  };
  quad({0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0});  // z = 0, normal -z
  quad({0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1});  // z = 1
  quad({0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1});  // y = 0
  quad({0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0});  // y = 1
  quad({0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0});  // x = 0
  quad({1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1});  // x = 1
  return soup;
}

// A binary STL of `n` facets of the given corners (3 per facet), normals zero.
std::string binaryStl(const std::vector<Vec3>& corners, const char* header = "test") {
  std::string out(80, ' ');
  std::memcpy(out.data(), header, std::strlen(header));
  const std::uint32_t n = std::uint32_t(corners.size() / 3);
  out.append(reinterpret_cast<const char*>(&n), 4);  // tests run on little-endian hosts
  for (std::uint32_t t = 0; t < n; ++t) {
    const float zero[3] = {0, 0, 0};
    out.append(reinterpret_cast<const char*>(zero), 12);
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = corners[3 * t + k];
      const float f[3] = {float(p.x), float(p.y), float(p.z)};
      out.append(reinterpret_cast<const char*>(f), 12);
    }
    out.append(2, '\0');
  }
  return out;
}

// What parseStl throws for `bytes`.
InputError stlError(const std::string& bytes, double unit = 1.0) {
  try {
    parseStl(bytes, "bad.stl", unit);
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError for a malformed STL");
  return InputError({}, "");
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

std::vector<std::int32_t> allTriangles(const TriangleMesh& mesh) {
  std::vector<std::int32_t> all(mesh.triangleCount());
  for (std::size_t t = 0; t < all.size(); ++t) all[t] = std::int32_t(t);
  return all;
}

std::vector<MeshContact> contactsOf(const TriangleMesh& mesh, const Vec3& x, double radius) {
  const std::vector<std::int32_t> all = allTriangles(mesh);
  std::vector<MeshContact> out(16);
  out.resize(std::size_t(
      sphereMeshContacts(mesh, all.data(), int(all.size()), x, radius, out.data(), 16)));
  return out;
}

// Brute-force distance from x to the mesh surface.
double meshDistance(const TriangleMesh& mesh, std::int32_t t, const Vec3& x) {
  const auto& tri = mesh.triangle(t);
  const TriangleClosest q =
      closestPointOnTriangle(x, mesh.vertex(tri[0]), mesh.vertex(tri[1]), mesh.vertex(tri[2]));
  return norm(x - q.point);
}

void requireSameGeometry(const TriangleMesh& a, const TriangleMesh& b, double tol) {
  REQUIRE(a.vertices().size() == b.vertices().size());
  REQUIRE(a.triangles() == b.triangles());
  for (std::size_t v = 0; v < a.vertices().size(); ++v)
    REQUIRE(norm(a.vertices()[v] - b.vertices()[v]) <= tol);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Welding and mesh structure

TEST_CASE("welding a cube soup shares its vertices and edges", "[sim][mesh]") {
  const TriangleMesh cube = TriangleMesh::fromSoup(cubeSoup());
  CHECK(cube.vertices().size() == 8);
  CHECK(cube.edges().size() == 18);
  CHECK(cube.triangleCount() == 12);
  CHECK(cube.boundaryEdgeCount() == 0);
  CHECK(cube.inconsistentEdgeCount() == 0);
  CHECK(cube.totalArea() == Approx(6.0).epsilon(1e-15));
  CHECK(cube.bounds().lo == Vec3{0, 0, 0});
  CHECK(cube.bounds().hi == Vec3{1, 1, 1});
  for (const MeshEdge& e : cube.edges()) {
    CHECK(e.triangles[0] >= 0);
    CHECK(e.triangles[1] >= 0);
  }
  // Every vertex of a cube has 3 neighbours along cube edges plus 0..3 along face diagonals.
  for (std::int32_t v = 0; v < 8; ++v) {
    int n = 0;
    cube.vertexNeighbors(v, n);
    CHECK(n >= 3);
    CHECK(n <= 6);
  }
  // Outward normals: from the cube's centre to each face.
  for (std::int32_t t = 0; t < 12; ++t) {
    const auto& tri = cube.triangle(t);
    const Vec3 centroid = (cube.vertex(tri[0]) + cube.vertex(tri[1]) + cube.vertex(tri[2])) / 3.0;
    CHECK(dot(cube.normal(t), centroid - Vec3{0.5, 0.5, 0.5}) > 0);
    CHECK(norm(cube.normal(t)) == Approx(1.0).epsilon(1e-15));
  }
}

TEST_CASE("welding merges corners within the tolerance only", "[sim][mesh]") {
  std::vector<Vec3> soup = cubeSoup();
  soup[4].x += 1e-10;  // a corner off by 1e-10 of a mesh 1.7 across: welded at 1e-8
  CHECK(TriangleMesh::fromSoup(soup).vertices().size() == 8);
  soup[4].x += 1e-6;  // now well apart: a ninth vertex and a crack (boundary edges)
  const TriangleMesh cracked = TriangleMesh::fromSoup(soup);
  CHECK(cracked.vertices().size() == 9);
  CHECK(cracked.boundaryEdgeCount() > 0);
}

TEST_CASE("flipped winding is counted as inconsistent edges", "[sim][mesh]") {
  std::vector<Vec3> soup = cubeSoup();
  std::swap(soup[1], soup[2]);  // first triangle wound the other way
  const TriangleMesh mesh = TriangleMesh::fromSoup(soup);
  CHECK(mesh.inconsistentEdgeCount() == 3);
}

TEST_CASE("a non-manifold edge is refused", "[sim][mesh]") {
  // Three triangles on the edge (0,0,0)-(1,0,0).
  const std::vector<Vec3> soup = {{0, 0, 0},  {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 0},
                                  {0, -1, 0}, {0, 0, 0}, {1, 0, 0}, {0, 0, 1}};
  try {
    TriangleMesh::fromSoup(soup, {}, "fin.stl");
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.location().file == "fin.stl");
    CHECK(contains(e.detail(), "shared by more than two triangles"));
  }
}

// ---------------------------------------------------------------------------------------------
// STL reading and writing

TEST_CASE("binary STL round trip keeps the geometry", "[sim][mesh][stl]") {
  // Coordinates exact in float: the round trip is exact.
  const TriangleMesh cube = TriangleMesh::fromSoup(cubeSoup());
  writeStlBinary("mesh-cube.stl", cube);
  StlReport report;
  const TriangleMesh back = readStl("mesh-cube.stl", 1.0, &report);
  CHECK(report.binary);
  CHECK(report.facets == 12);
  CHECK(report.warnings.empty());
  requireSameGeometry(cube, back, 0.0);
  CHECK(std::filesystem::file_size("mesh-cube.stl") == 84 + 50 * 12);
  // Arbitrary coordinates round to float: within 3e-7 of the radius (half a float ulp per axis).
  const TriangleMesh drum = makeDrumMesh(0.042, 0.04, 32, 4, 2, true);
  writeStlBinary("mesh-drum.stl", drum);
  requireSameGeometry(drum, readStl("mesh-drum.stl", 1.0), 0.042 * 3e-7);
  std::filesystem::remove("mesh-cube.stl");
  std::filesystem::remove("mesh-drum.stl");
}

TEST_CASE("ASCII STL round trip is exact", "[sim][mesh][stl]") {
  const TriangleMesh drum = makeDrumMesh(0.042, 0.04, 32, 4, 2, true);
  writeStlAscii("mesh-drum-ascii.stl", drum, 1.0, "drum");
  StlReport report;
  const TriangleMesh back = readStl("mesh-drum-ascii.stl", 1.0, &report);
  CHECK_FALSE(report.binary);
  CHECK(report.name == "drum");
  CHECK(report.facets == std::int64_t(drum.triangleCount()));
  requireSameGeometry(drum, back, 0.0);
  for (std::size_t t = 0; t < drum.triangleCount(); ++t)
    CHECK(norm(back.normal(std::int32_t(t)) - drum.normal(std::int32_t(t))) < 1e-15);
  std::filesystem::remove("mesh-drum-ascii.stl");
}

TEST_CASE("STL units: a file in mm reads as metres with unit 1e-3", "[sim][mesh][stl]") {
  const TriangleMesh cube = TriangleMesh::fromSoup(cubeSoup());  // 1 m cube
  writeStlAscii("mesh-mm.stl", cube, 1e-3);                      // written in mm: 1000
  const std::string text = slurp("mesh-mm.stl");
  CHECK(contains(text, "vertex 1000 1000 1000"));
  const TriangleMesh in_m = readStl("mesh-mm.stl", 1e-3);
  CHECK(in_m.bounds().hi == Vec3{1, 1, 1});
  CHECK(in_m.totalArea() == Approx(6.0).epsilon(1e-15));
  const TriangleMesh as_m = readStl("mesh-mm.stl", 1.0);  // the same file taken as metres
  CHECK(as_m.bounds().hi == Vec3{1000, 1000, 1000});
  writeStlBinary("mesh-mm.stl", cube, 1e-3);
  CHECK(readStl("mesh-mm.stl", 1e-3).bounds().hi == Vec3{1, 1, 1});
  std::filesystem::remove("mesh-mm.stl");
}

TEST_CASE("a binary STL whose header starts with 'solid' is read as binary", "[sim][mesh][stl]") {
  const std::string bytes = binaryStl(cubeSoup(), "solid cube exported by a CAD tool");
  StlReport report;
  const TriangleMesh mesh = parseStl(bytes, "cad.stl", 1.0, &report);
  CHECK(report.binary);
  CHECK(mesh.triangleCount() == 12);
  CHECK(mesh.vertices().size() == 8);
}

TEST_CASE("malformed binary STL gives located errors", "[sim][mesh][stl]") {
  const std::string good = binaryStl(cubeSoup());
  REQUIRE(good.size() == 684);
  SECTION("missing file") {
    try {
      readStl("no-such-mesh.stl", 1.0);
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK(e.location().file == "no-such-mesh.stl");
      CHECK(std::string(e.what()) == "no-such-mesh.stl: STL file not found");
    }
  }
  SECTION("truncated") {
    const InputError e = stlError(good.substr(0, 684 - 10));
    CHECK(e.location().file == "bad.stl");
    CHECK(e.detail() ==
          "binary STL declares 12 triangles, which take 84 + 50 x 12 = 684 bytes, but the file has "
          "674 bytes: truncated at triangle 11 (byte offset 634)");
  }
  SECTION("truncated, header starting with 'solid'") {
    const InputError e = stlError(binaryStl(cubeSoup(), "solid x").substr(0, 300));
    CHECK(contains(e.detail(), "truncated at triangle 4 (byte offset 284)"));
    CHECK(contains(e.detail(), "starts with 'solid' but holds non-text bytes"));
  }
  SECTION("wrong triangle count") {
    std::string bad = good;
    const std::uint32_t n = 11;
    std::memcpy(bad.data() + 80, &n, 4);
    CHECK(stlError(bad).detail() ==
          "binary STL declares 11 triangles, which take 84 + 50 x 11 = 634 bytes, but the file has "
          "684 bytes: 50 bytes beyond the last triangle (wrong triangle count?)");
  }
  SECTION("zero triangles") {
    CHECK(stlError(good.substr(0, 80) + std::string(4, '\0')).detail() ==
          "binary STL declares 0 triangles: expected at least one");
  }
  SECTION("too short") {
    CHECK(contains(stlError(good.substr(0, 40)).detail(), "file has 40 bytes: too short"));
  }
  SECTION("NaN vertex") {
    std::string bad = good;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    // Triangle 3, vertex 2, y: 84 + 50 * 3 + 12 (normal) + 12 (vertex 1) + 4.
    std::memcpy(bad.data() + 84 + 150 + 12 + 12 + 4, &nan, 4);
    const InputError e = stlError(bad);
    CHECK(e.detail() ==
          "triangle 3 (byte offset 234): vertex 2 y is NaN (at byte offset 262): coordinates must "
          "be finite numbers");
  }
  SECTION("infinite vertex") {
    std::string bad = good;
    const float inf = std::numeric_limits<float>::infinity();
    std::memcpy(bad.data() + 84 + 12, &inf, 4);  // triangle 0, vertex 1, x
    CHECK(contains(stlError(bad).detail(), "triangle 0 (byte offset 84): vertex 1 x is infinite"));
  }
  SECTION("every facet degenerate") {
    const std::vector<Vec3> flat = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};  // collinear
    CHECK(stlError(binaryStl(flat)).detail() == "all 1 facets are degenerate (zero area)");
  }
  SECTION("bad unit") {
    CHECK(contains(stlError(good, 0.0).detail(), "STL unit must be a positive length"));
  }
}

TEST_CASE("degenerate facets are dropped with a located warning", "[sim][mesh][stl]") {
  std::vector<Vec3> soup = cubeSoup();
  soup.insert(soup.begin() + 3, {{0, 0, 0}, {0.5, 0, 0}, {1, 0, 0}});  // facet 1: zero area
  soup.insert(soup.end(), {{1, 1, 1}, {1, 1, 1}, {0, 0, 1}});          // facet 13: two equal
  StlReport report;
  const TriangleMesh mesh = parseStl(binaryStl(soup), "slivers.stl", 1.0, &report);
  CHECK(report.facets == 14);
  CHECK(report.degenerate_dropped == 2);
  REQUIRE(report.warnings.size() == 2);
  CHECK(report.warnings[0] ==
        "dropped degenerate (zero-area) facet at triangle 1 (byte offset 134)");
  CHECK(report.warnings[1] ==
        "dropped degenerate (zero-area) facet at triangle 13 (byte offset 734)");
  // The rest is the closed cube (the sliver's midpoint vertex went with it).
  CHECK(mesh.triangleCount() == 12);
  CHECK(mesh.vertices().size() == 8);
  CHECK(mesh.boundaryEdgeCount() == 0);
}

namespace {

// A two-facet ASCII STL; `facet2` replaces the second facet's text.
// Lines 2-8 of asciiStl().
const char* const kFacet1 =
    "  facet normal 0 0 1\n"
    "    outer loop\n"
    "      vertex 0 0 0\n"
    "      vertex 1 0 0\n"
    "      vertex 1 1 0\n"
    "    endloop\n"
    "  endfacet\n";
// Lines 9-15 of asciiStl().
const char* const kFacet2 =
    "  facet normal 0 0 1\n"
    "    outer loop\n"
    "      vertex 0 0 0\n"
    "      vertex 1 1 0\n"
    "      vertex 0 1 0\n"
    "    endloop\n"
    "  endfacet\n";

// A two-facet ASCII STL, 16 lines; `facet2` replaces the second facet's text (from line 9).
std::string asciiStl(const std::string& facet2 = kFacet2) {
  return "solid square\n" + std::string(kFacet1) + facet2 + "endsolid square\n";
}

}  // namespace

TEST_CASE("ASCII STL reads facets, names and warnings", "[sim][mesh][stl]") {
  StlReport report;
  const TriangleMesh mesh = parseStl(asciiStl(), "square.stl", 1.0, &report);
  CHECK_FALSE(report.binary);
  CHECK(report.name == "square");
  CHECK(mesh.triangleCount() == 2);
  CHECK(mesh.vertices().size() == 4);
  CHECK(mesh.edges().size() == 5);
  CHECK(mesh.totalArea() == Approx(1.0).epsilon(1e-15));
  CHECK(report.warnings.empty());
  // Upper case keywords, CRLF line ends, '+' signs and exponents are accepted.
  std::string shouty = asciiStl();
  for (char& c : shouty) c = char(std::toupper(static_cast<unsigned char>(c)));
  std::string crlf;
  for (char c : shouty) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  const std::string pos = "vertex +1.0E+00 0 0";
  crlf.replace(crlf.find("VERTEX 1 0 0"), 12, pos);
  CHECK(parseStl(crlf, "shouty.stl", 1.0).triangleCount() == 2);
  // A stored normal opposite to the winding is reported, the winding wins.
  std::string flipped = asciiStl();
  flipped.replace(flipped.find("normal 0 0 1"), 12, "normal 0 0 -1");
  parseStl(flipped, "flipped.stl", 1.0, &report);
  CHECK(report.normal_mismatches == 1);
  REQUIRE(report.warnings.size() == 1);
  CHECK(contains(report.warnings[0], "first: line 2"));
}

TEST_CASE("ASCII STL with several solids or a byte-order mark", "[sim][mesh][stl]") {
  // Two solids one after the other: one mesh, welded across them.
  const std::string two = "solid a\n" + std::string(kFacet1) + "endsolid a\nsolid b\n" +
                          std::string(kFacet2) + "endsolid b";  // no final newline
  StlReport report;
  const TriangleMesh mesh = parseStl(two, "two.stl", 1.0, &report);
  CHECK(report.name == "a");
  CHECK(mesh.triangleCount() == 2);
  CHECK(mesh.vertices().size() == 4);
  CHECK(parseStl("\xEF\xBB\xBF" + asciiStl(), "bom.stl", 1.0).triangleCount() == 2);
  // Something after the last endsolid.
  CHECK(std::string(stlError(asciiStl() + "junk\n").what()) ==
        "bad.stl:17:1: expected 'solid' or the end of the file, found 'junk'");
}

TEST_CASE("STL writers are atomic and never write a 'solid' binary header", "[sim][mesh][stl]") {
  const TriangleMesh cube = TriangleMesh::fromSoup(cubeSoup());
  std::filesystem::remove_all("mesh-out");
  std::filesystem::create_directory("mesh-out");
  writeStlBinary("mesh-out/cube.stl", cube, 1.0, "solid cube");
  writeStlAscii("mesh-out/cube-ascii.stl", cube);
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator("mesh-out")) {
    ++files;
    CHECK(entry.path().extension() == ".stl");  // no temporary left behind
  }
  CHECK(files == 2);
  const std::string bytes = slurp("mesh-out/cube.stl");
  CHECK(bytes.compare(0, 10, "Solid cube") == 0);
  // Into a folder that does not exist: an error, and nothing written.
  CHECK_THROWS_AS(writeStlBinary("mesh-out/missing/cube.stl", cube), Error);
  CHECK_FALSE(std::filesystem::exists("mesh-out/missing"));
  std::filesystem::remove_all("mesh-out");
}

TEST_CASE("malformed ASCII STL gives errors with line and column", "[sim][mesh][stl]") {
  SECTION("misspelt keyword") {
    const InputError e = stlError(
        asciiStl("  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertx 1 1 0\n"));
    CHECK(e.location().line == 12);
    CHECK(e.location().column == 7);
    CHECK(std::string(e.what()) == "bad.stl:12:7: expected 'vertex', found 'vertx'");
  }
  SECTION("not a number") {
    const InputError e = stlError(asciiStl(
        "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 1,5 0\n"));
    CHECK(std::string(e.what()) == "bad.stl:12:16: expected a number (vertex 2 y), found '1,5'");
  }
  SECTION("NaN coordinate") {
    const InputError e = stlError(asciiStl(
        "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 nan 0\n"));
    CHECK(std::string(e.what()) ==
          "bad.stl:12:16: non-finite vertex 2 y 'nan': coordinates must be finite numbers");
  }
  SECTION("infinite coordinate") {
    const InputError e =
        stlError(asciiStl("  facet normal 0 0 1\n    outer loop\n      vertex -inf 0 0\n"));
    CHECK(e.location().line == 11);
    CHECK(contains(e.detail(), "non-finite vertex 1 x '-inf'"));
  }
  SECTION("four vertices in a loop") {
    const InputError e = stlError(
        asciiStl("  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 1 0\n"
                 "      vertex 0 1 0\n      vertex 0 2 0\n    endloop\n  endfacet\n"));
    CHECK(std::string(e.what()) == "bad.stl:14:7: expected 'endloop', found 'vertex'");
  }
  SECTION("truncated (no endsolid)") {
    const std::string text = asciiStl();
    const InputError e = stlError(text.substr(0, text.find("endsolid")));
    CHECK(e.location().line == 16);
    CHECK(e.detail() == "expected 'facet' or 'endsolid', found the end of the file");
  }
  SECTION("truncated inside a facet") {
    const std::string text = asciiStl();
    const InputError e = stlError(text.substr(0, text.find("endloop")));
    CHECK(e.detail() == "expected 'endloop', found the end of the file");
  }
  SECTION("no facets") {
    CHECK(stlError("solid empty\nendsolid empty\n").detail() ==
          "ASCII STL has no facets: expected at least one 'facet normal ...' block");
  }
  SECTION("degenerate ASCII facet is located by line") {
    StlReport report;
    parseStl(asciiStl("  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n"
                      "      vertex 1 1 0\n      vertex 2 2 0\n    endloop\n  endfacet\n"),
             "sliver.stl", 1.0, &report);
    REQUIRE(report.warnings.size() == 1);
    CHECK(report.warnings[0] == "dropped degenerate (zero-area) facet at line 9");
  }
}

TEST_CASE("random bytes never crash the STL reader", "[sim][mesh][stl]") {
  std::mt19937_64 rng(7);
  const std::string good = binaryStl(cubeSoup());
  for (int trial = 0; trial < 300; ++trial) {
    std::string bytes = trial % 2 ? good : asciiStl();
    const int flips = 1 + int(rng() % 8);
    for (int k = 0; k < flips; ++k) bytes[rng() % bytes.size()] = char(rng() % 256);
    if (trial % 3 == 0) bytes.resize(rng() % bytes.size());
    try {
      parseStl(bytes, "fuzz.stl", 1.0);
    } catch (const InputError&) {
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Closest point and contact features

TEST_CASE("closest point regions match hand-computed answers", "[sim][mesh][contact]") {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  struct Case {
    Vec3 p, q;
    FeatureKind kind;
    int local;
  };
  const Case cases[] = {
      {{0.25, 0.25, 1}, {0.25, 0.25, 0}, FeatureKind::face, 0},
      {{0.2, 0.3, -2}, {0.2, 0.3, 0}, FeatureKind::face, 0},
      {{-1, -1, 0.5}, a, FeatureKind::vertex, 0},
      {{2, -0.5, 0}, b, FeatureKind::vertex, 1},
      {{-1, 2, 0}, c, FeatureKind::vertex, 2},
      {{0.5, -1, 3}, {0.5, 0, 0}, FeatureKind::edge, 0},  // below ab
      {{1, 1, 0}, {0.5, 0.5, 0}, FeatureKind::edge, 1},   // beyond bc
      {{0.75, 0.75, 1}, {0.5, 0.5, 0}, FeatureKind::edge, 1},
      {{-1, 0.5, 0}, {0, 0.5, 0}, FeatureKind::edge, 2},  // left of ca
      {{-0.5, 0.25, 7}, {0, 0.25, 0}, FeatureKind::edge, 2},
  };
  for (const Case& k : cases) {
    const TriangleClosest r = closestPointOnTriangle(k.p, a, b, c);
    CAPTURE(k.p.x, k.p.y, k.p.z);
    CHECK(r.kind == k.kind);
    CHECK(r.local == k.local);
    CHECK(norm(r.point - k.q) < 1e-15);
  }
}

TEST_CASE("closest points agree with brute-force minimisation", "[sim][mesh][contact]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)}, c{u(rng), u(rng), u(rng)};
    const Vec3 p{u(rng), u(rng), u(rng)};
    const TriangleClosest r = closestPointOnTriangle(p, a, b, c);
    double best = 1e300;
    const int n = 300;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const Vec3 q = a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n);
        best = std::min(best, norm(p - q));
      }
    CHECK(norm(p - r.point) <= best + 1e-12);
    CHECK(norm(p - r.point) >= best - 0.05);  // sampling step <= 2 x 7/300
  }
}

namespace {

// The sphere at x sees exactly one contact, as from the plane z = 0 below it.
void requirePlaneLike(const TriangleMesh& mesh, const Vec3& x, double radius) {
  const std::vector<MeshContact> c = contactsOf(mesh, x, radius);
  char where[200];
  std::snprintf(where, sizeof where,
                "x = (%.17g, %.17g, %.17g), %zu contacts, first kind %d n = (%.3g, %.3g)", x.x, x.y,
                x.z, c.size(), c.empty() ? -1 : c[0].kind, c.empty() ? 0.0 : c[0].normal.x,
                c.empty() ? 0.0 : c[0].normal.y);
  INFO(where);
  REQUIRE(c.size() == 1);
  CHECK(std::abs(c[0].normal.x) <= 1e-12);
  CHECK(std::abs(c[0].normal.y) <= 1e-12);
  CHECK(std::abs(c[0].normal.z - 1) <= 1e-12);
  CHECK(std::abs(c[0].distance - x.z) <= 1e-12 * x.z);
  CHECK(std::abs(c[0].point.z) <= 1e-12 * x.z);
  CHECK(norm(c[0].point + c[0].normal * c[0].distance - x) <= 1e-12 * radius);
}

}  // namespace

TEST_CASE("a sphere over a flat two-triangle square sees one plane contact",
          "[sim][mesh][contact]") {
  const double L = 0.1, r = 0.01;
  const TriangleMesh square =
      makeRectangleMesh({0, 0, 0}, {L / 2, 0, 0}, {0, L / 2, 0}, {0, 0, 1}, 1, 1);
  REQUIRE(square.triangleCount() == 2);
  REQUIRE(square.edges().size() == 5);
  // Shared diagonal from (-L/2, -L/2) to (L/2, L/2); its end vertices belong to both triangles.
  for (double h : {0.1 * r, 0.5 * r, 0.999 * r}) {
    for (double s : {-0.5, -0.31, -0.1, 0.0, 1.0 / 3.0, 0.25, 0.4999, 0.5})
      requirePlaneLike(square, {s * L, s * L, h}, r);     // on the diagonal
    requirePlaneLike(square, {-L / 2, -L / 2, h}, r);     // shared vertex
    requirePlaneLike(square, {L / 2, L / 2, h}, r);       // shared vertex
    requirePlaneLike(square, {L / 2, -L / 2, h}, r);      // corner, one triangle
    requirePlaneLike(square, {0.2 * L, -0.1 * L, h}, r);  // inside a triangle
    requirePlaneLike(square, {-0.2 * L, 0.3 * L, h}, r);  // the other
    requirePlaneLike(square, {0.0, -L / 2, h}, r);        // on a boundary edge
  }
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-L / 2, L / 2), hz(0.05 * r, 0.999 * r);
  for (int trial = 0; trial < 2000; ++trial) {
    const double s = u(rng);
    // Half the trials within 1e-15 .. 1e-9 of the diagonal, on either side.
    const double off = trial % 2 ? 0.0 : std::pow(10.0, -15 + 6 * (u(rng) / L + 0.5)) * L;
    const Vec3 x{std::clamp(s + off, -L / 2, L / 2), std::clamp(s - off, -L / 2, L / 2), hz(rng)};
    requirePlaneLike(square, trial % 2 ? Vec3{u(rng), u(rng), x.z} : x, r);
  }
  // Out of reach: nothing.
  CHECK(contactsOf(square, {0, 0, r}, r).empty());
  CHECK(contactsOf(square, {0, 0, 2 * r}, r).empty());
  // The other side (the surface is two-sided): normal -z.
  const std::vector<MeshContact> below = contactsOf(square, {0.01, -0.02, -0.5 * r}, r);
  REQUIRE(below.size() == 1);
  CHECK(below[0].normal == Vec3{0, 0, -1});
  CHECK(below[0].distance == 0.5 * r);
}

TEST_CASE("a sphere over a finer flat mesh sees one plane contact at every vertex and edge",
          "[sim][mesh][contact]") {
  const double r = 0.004;
  // 5 x 4 quads over 0.1 x 0.08 m, in the plane z = 0: interior vertices shared by 6 triangles.
  const TriangleMesh plate =
      makeRectangleMesh({0.01, -0.02, 0}, {0.05, 0, 0}, {0, 0.04, 0}, {0, 0, 1}, 5, 4);
  REQUIRE(plate.triangleCount() == 40);
  for (double h : {0.2 * r, 0.9 * r}) {
    for (const Vec3& v : plate.vertices()) requirePlaneLike(plate, {v.x, v.y, h}, r);
    for (const MeshEdge& e : plate.edges())
      for (double t : {0.5, 0.123, 1e-13, 1 - 1e-13}) {
        const Vec3 p = plate.vertex(e.vertices[0]) * (1 - t) + plate.vertex(e.vertices[1]) * t;
        requirePlaneLike(plate, {p.x, p.y, h}, r);
      }
  }
}

TEST_CASE("a sphere over a tilted flat mesh sees one plane contact", "[sim][mesh][contact]") {
  // A 6 x 5 plate in a plane with an awkward normal, away from the origin: the corners and
  // normals carry rounding, and the contacts must still be one per position, as from a plane.
  const double r = 0.003;
  const Vec3 n = normalizedOrZero(Vec3{0.3, -0.5, 0.81});
  const Vec3 u = normalizedOrZero(cross(n, Vec3{1, 0, 0})) * 0.04;
  const Vec3 v = normalizedOrZero(cross(n, u)) * 0.03;
  const Vec3 c{0.123, -0.456, 0.789};
  const TriangleMesh plate = makeRectangleMesh(c, u, v, n, 6, 5);
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> s(-1, 1), hz(0.05 * r, 0.999 * r);
  std::vector<Vec3> spots;
  for (const Vec3& p : plate.vertices()) spots.push_back(p);
  for (const MeshEdge& e : plate.edges())
    for (double t : {0.5, 0.3, 1e-12, 1 - 1e-12})
      spots.push_back(plate.vertex(e.vertices[0]) * (1 - t) + plate.vertex(e.vertices[1]) * t);
  for (int k = 0; k < 500; ++k) spots.push_back(c + u * s(rng) + v * s(rng));
  for (const Vec3& p : spots) {
    const double h = hz(rng);
    const Vec3 x = p + n * h;
    const double height = dot(x - c, n);  // from the plane through c
    const std::vector<MeshContact> k = contactsOf(plate, x, r);
    CAPTURE(x.x, x.y, x.z);
    REQUIRE(k.size() == 1);
    CHECK(norm(k[0].normal - n) <= 1e-12);
    CHECK(std::abs(k[0].distance - height) <= 1e-12 * height);
  }
}

TEST_CASE("a sphere moved across the shared edge sees no jump", "[sim][mesh][contact]") {
  const double L = 0.1, r = 0.01, h = 0.6 * r;
  const TriangleMesh square =
      makeRectangleMesh({0, 0, 0}, {L / 2, 0, 0}, {0, L / 2, 0}, {0, 0, 1}, 1, 1);
  // Across the diagonal along (1, -1): offsets from -1e-3 L to 1e-3 L, finer near 0.
  std::vector<double> offsets;
  for (int k = -30; k <= 30; ++k) offsets.push_back(1e-3 * L * k / 30.0);
  for (int e = -16; e <= -4; ++e) {
    offsets.push_back(std::pow(10.0, e) * L);
    offsets.push_back(-std::pow(10.0, e) * L);
  }
  std::sort(offsets.begin(), offsets.end());
  MeshContact previous{};
  bool first = true;
  for (double s : {0.0, 0.013, -0.02})
    for (double off : offsets) {
      const std::vector<MeshContact> c = contactsOf(square, {s + off, s - off, h}, r);
      REQUIRE(c.size() == 1);
      if (!first) {
        CHECK(norm(c[0].normal - previous.normal) <= 1e-12);
        CHECK(std::abs(c[0].distance - previous.distance) <= 1e-12 * h);
      }
      previous = c[0];
      first = false;
    }
}

TEST_CASE("rolling over a convex ridge turns the normal smoothly", "[sim][mesh][contact]") {
  // A roof: two faces meeting at the ridge x = 0, z = 0, sloping down at 10 degrees.
  const double r = 0.005, slope = 10 * std::numbers::pi / 180;
  const double c = std::cos(slope), s = std::sin(slope);
  std::vector<Vec3> soup;
  const Vec3 p0{0, -0.05, 0}, p1{0, 0.05, 0}, left{-0.05 * c, 0, -0.05 * s},
      right{0.05 * c, 0, -0.05 * s};
  const Vec3 l0 = left + Vec3{0, -0.05, 0}, l1 = left + Vec3{0, 0.05, 0};
  const Vec3 r0 = right + Vec3{0, -0.05, 0}, r1 = right + Vec3{0, 0.05, 0};
  soup.insert(soup.end(), {l0, p0, p1, l0, p1, l1, p0, r0, r1, p0, r1, p1});
  const TriangleMesh roof = TriangleMesh::fromSoup(soup);
  REQUIRE(roof.edges().size() == 9);
  const double h = 0.7 * r;  // distance kept constant: the centre follows the offset surface
  Vec3 previous;
  int edge_contacts = 0;
  const int n = 400;
  for (int k = 0; k <= n; ++k) {
    const double phi = -0.5 + double(k) / n;  // rad, polar angle from +z around the ridge
    const double x_edge = (phi > 0 ? 1 : -1) * 0.02 * (std::abs(phi) - slope);
    // Path: over the left face, around the ridge on a circle, over the right face.
    Vec3 x;
    if (std::abs(phi) <= slope)
      x = {h * std::sin(phi), 0.003, h * std::cos(phi)};
    else
      x = {x_edge + (phi > 0 ? 1 : -1) * h * s, 0.003, -std::abs(x_edge) * std::tan(slope) + h * c};
    const std::vector<MeshContact> contacts = contactsOf(roof, x, r);
    REQUIRE(contacts.size() == 1);
    if (contacts[0].kind == 1) ++edge_contacts;
    if (k > 0) CHECK(norm(contacts[0].normal - previous) <= 0.01);  // Lipschitz in the step
    previous = contacts[0].normal;
    if (std::abs(phi) < slope - 1e-9) CHECK(contacts[0].kind == 1);
    if (std::abs(phi) > slope + 1e-9) CHECK(contacts[0].kind == 0);
    CHECK(contacts[0].distance == Approx(h).epsilon(1e-12));
  }
  CHECK(edge_contacts > 0);
}

TEST_CASE("concave creases give two face contacts, convex edges and corners one",
          "[sim][mesh][contact]") {
  const double r = 0.01;
  SECTION("concave L: floor and wall") {
    std::vector<Vec3> soup;
    const Vec3 a{0, -0.1, 0}, b{0, 0.1, 0}, f0{0.1, -0.1, 0}, f1{0.1, 0.1, 0};
    const Vec3 w0{0, -0.1, 0.1}, w1{0, 0.1, 0.1};
    soup.insert(soup.end(), {a, f0, f1, a, f1, b, a, b, w1, a, w1, w0});
    const TriangleMesh corner = TriangleMesh::fromSoup(soup);
    REQUIRE(corner.vertices().size() == 6);
    for (double y : {0.0, 0.031, -0.05}) {
      const std::vector<MeshContact> c = contactsOf(corner, {0.9 * r, y, 0.8 * r}, r);
      REQUIRE(c.size() == 2);
      CHECK(c[0].kind == 0);
      CHECK(c[1].kind == 0);
      const double d0 = std::min(c[0].distance, c[1].distance);
      const double d1 = std::max(c[0].distance, c[1].distance);
      CHECK(d0 == Approx(0.8 * r).epsilon(1e-12));
      CHECK(d1 == Approx(0.9 * r).epsilon(1e-12));
    }
    // Exactly on the bisector.
    const std::vector<MeshContact> c = contactsOf(corner, {0.7 * r, 0.0, 0.7 * r}, r);
    REQUIRE(c.size() == 2);
    CHECK(c[0].distance == Approx(0.7 * r).epsilon(1e-12));
    CHECK(c[1].distance == Approx(0.7 * r).epsilon(1e-12));
  }
  SECTION("convex cube edges and corners") {
    const TriangleMesh cube = TriangleMesh::fromSoup(cubeSoup());
    // Beyond the edge x = 1, z = 1, along the bisector: one edge contact.
    const double d = 0.5 * r;
    std::vector<MeshContact> c =
        contactsOf(cube, {1 + d / std::sqrt(2.0), 0.37, 1 + d / std::sqrt(2.0)}, r);
    REQUIRE(c.size() == 1);
    CHECK(c[0].kind == 1);
    CHECK(c[0].distance == Approx(d).epsilon(1e-12));
    CHECK(norm(c[0].normal - Vec3{1, 0, 1} / std::sqrt(2.0)) < 1e-12);
    // Beyond the corner (1, 1, 1): one vertex contact.
    c = contactsOf(cube, Vec3{1, 1, 1} + Vec3{1, 1, 1} * (d / std::sqrt(3.0)), r);
    REQUIRE(c.size() == 1);
    CHECK(c[0].kind == 2);
    CHECK(c[0].distance == Approx(d).epsilon(1e-12));
    CHECK(norm(c[0].point - Vec3{1, 1, 1}) == 0);
    // Over the face diagonal of the top face: one face-like contact.
    c = contactsOf(cube, {0.3, 0.3, 1 + d}, r);
    REQUIRE(c.size() == 1);
    CHECK(c[0].normal == Vec3{0, 0, 1});
    CHECK(c[0].distance == Approx(d).epsilon(1e-12));
    // Inside the cube near a corner: three face contacts (a concave corner from inside).
    c = contactsOf(cube, {0.2 * r, 0.3 * r, 0.4 * r}, r);
    REQUIRE(c.size() == 3);
    for (const MeshContact& k : c) CHECK(k.kind == 0);
  }
  SECTION("max_out keeps the closest contacts") {
    const TriangleMesh cube = TriangleMesh::fromSoup(cubeSoup());
    const std::vector<std::int32_t> all = allTriangles(cube);
    MeshContact out[2];
    const int n = sphereMeshContacts(cube, all.data(), int(all.size()), {0.2 * r, 0.3 * r, 0.4 * r},
                                     r, out, 2);
    REQUIRE(n == 2);
    CHECK(out[0].distance + out[1].distance == Approx(0.5 * r).epsilon(1e-12));
  }
}

TEST_CASE("inside a fine cylinder mesh the contacts are the chord distances",
          "[sim][mesh][contact]") {
  const double R = 0.042, r = 0.002;
  const int n = 256;
  const TriangleMesh drum = makeCylinderMesh(R, 0.04, n, 8, true);
  const MeshGrid grid(drum);
  const double apothem = R * std::cos(std::numbers::pi / n);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(0, 2 * std::numbers::pi), z(0.005, 0.035),
      gap(0.05 * r, 0.95 * r);
  std::vector<std::int32_t> cand;
  MeshContact out[8];
  int creases = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    // Every fourth trial exactly at a crease angle or on a ring.
    double phi = angle(rng);
    if (trial % 4 == 1) phi = 2 * std::numbers::pi * double(rng() % n) / n;
    const double zz = trial % 4 == 2 ? 0.04 * double(1 + rng() % 7) / 8 : z(rng);
    const double rho = apothem - gap(rng);
    const Vec3 x{rho * std::cos(phi), rho * std::sin(phi), zz};
    grid.candidates(x, r, cand);
    const int m = sphereMeshContacts(drum, cand.data(), int(cand.size()), x, r, out, 8);
    CAPTURE(trial, phi, zz, rho);
    REQUIRE(m >= 1);
    REQUIRE(m <= 2);
    creases += m == 2;
    // Facet k spans angles [2 pi k / n, 2 pi (k + 1) / n]; its plane is at the apothem.
    const int k = int(std::floor(phi / (2 * std::numbers::pi / n))) % n;
    bool facet_found = false;
    for (int i = 0; i < m; ++i) {
      const Vec3& p = out[i].point;
      const double mid_p = std::atan2(p.y, p.x);
      const int kp = int(std::floor((mid_p < 0 ? mid_p + 2 * std::numbers::pi : mid_p) /
                                    (2 * std::numbers::pi / n))) %
                     n;
      const double mid = 2 * std::numbers::pi * (kp + 0.5) / n;
      const double chord = apothem - rho * std::cos(phi - mid);
      CHECK(std::abs(out[i].distance - chord) <= 1e-12 * chord);
      CHECK(dot(out[i].normal, Vec3{std::cos(mid), std::sin(mid), 0}) ==
            Approx(-1.0).epsilon(1e-12));
      facet_found = facet_found || kp == k || (m == 2);
    }
    CHECK(facet_found);
    // The same through the grid as over all triangles.
    const std::vector<MeshContact> all = contactsOf(drum, x, r);
    REQUIRE(int(all.size()) == m);
    for (int i = 0; i < m; ++i) CHECK(all[std::size_t(i)].feature == out[i].feature);
  }
  CHECK(creases > 0);  // some spheres sat across a crease and touched both facets
}

TEST_CASE("outside a cylinder mesh a crease is one convex edge contact", "[sim][mesh][contact]") {
  const double R = 0.042, r = 0.002;
  const int n = 64;
  const TriangleMesh pipe = makeCylinderMesh(R, 0.04, n, 4, false);
  for (int k = 0; k < n; k += 5) {
    const double phi = 2 * std::numbers::pi * k / n;
    const Vec3 x{(R + 0.5 * r) * std::cos(phi), (R + 0.5 * r) * std::sin(phi), 0.0123};
    const std::vector<MeshContact> c = contactsOf(pipe, x, r);
    REQUIRE(c.size() == 1);
    CHECK(c[0].kind == 1);
    CHECK(c[0].distance == Approx(0.5 * r).epsilon(1e-9));
  }
}

// ---------------------------------------------------------------------------------------------
// Candidate grid

TEST_CASE("grid candidates include every triangle within reach", "[sim][mesh][grid]") {
  const TriangleMesh drum = makeDrumMesh(0.042, 0.04, 64, 13, 2, true);
  for (double cell : {0.0, 0.001, 0.02}) {
    const MeshGrid grid(drum, cell);
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(-0.05, 0.05), uz(-0.01, 0.05), reach(1e-4, 0.01);
    std::vector<std::int32_t> cand;
    for (int trial = 0; trial < 1000; ++trial) {
      const Vec3 x{u(rng), u(rng), uz(rng)};
      const double d = reach(rng);
      grid.candidates(x, d, cand);
      CHECK(std::is_sorted(cand.begin(), cand.end()));
      CHECK(std::adjacent_find(cand.begin(), cand.end()) == cand.end());
      for (std::int32_t t = 0; t < std::int32_t(drum.triangleCount()); ++t)
        if (meshDistance(drum, t, x) < d) CHECK(std::binary_search(cand.begin(), cand.end(), t));
    }
  }
  // Far away: nothing; a huge reach: everything.
  const MeshGrid grid(drum);
  std::vector<std::int32_t> cand{1, 2, 3};
  grid.candidates({1, 1, 1}, 0.01, cand);
  CHECK(cand.empty());
  grid.candidates({0, 0, 0.02}, 1.0, cand);
  CHECK(cand.size() == drum.triangleCount());
}

// ---------------------------------------------------------------------------------------------
// Generators and the benchmark drum

TEST_CASE("generated drum is closed with inward normals", "[sim][mesh]") {
  const double R = 0.042, L = 0.04;
  const TriangleMesh drum = makeDrumMesh(R, L, 64, 13, 2, true);
  CHECK(drum.triangleCount() == 2048);
  CHECK(drum.boundaryEdgeCount() == 0);
  CHECK(drum.inconsistentEdgeCount() == 0);
  // Euler characteristic of a sphere-like closed surface: V - E + F = 2.
  CHECK(std::int64_t(drum.vertices().size()) - std::int64_t(drum.edges().size()) +
            std::int64_t(drum.triangleCount()) ==
        2);
  for (std::int32_t t = 0; t < std::int32_t(drum.triangleCount()); ++t) {
    const auto& tri = drum.triangle(t);
    const Vec3 centroid = (drum.vertex(tri[0]) + drum.vertex(tri[1]) + drum.vertex(tri[2])) / 3.0;
    CHECK(dot(drum.normal(t), Vec3{0, 0, L / 2} - centroid) > 0);
  }
  const double n = 64;
  const double area = 2 * n * R * std::sin(std::numbers::pi / n) * L +
                      2 * 0.5 * n * R * R * std::sin(2 * std::numbers::pi / n);
  CHECK(drum.totalArea() == Approx(area).epsilon(1e-12));
  CHECK(makeCylinderMesh(R, L, 64, 13, false).boundaryEdgeCount() == 2 * 64);
  CHECK(makeDiskMesh(R, 0.0, 64, 3, true).normal(0) == Vec3{0, 0, 1});
  CHECK(makeDiskMesh(R, 0.0, 64, 3, false).normal(5) == Vec3{0, 0, -1});
}

TEST_CASE("the benchmark drum data set matches its generator", "[sim][mesh][data]") {
  const std::string path = std::string(GRAINTWIN_SOURCE_DIR) + "/datasets/meshes/drum-84mm.stl";
  StlReport report;
  const TriangleMesh file = readStl(path, 1e-3, &report);
  CHECK(report.binary);
  CHECK(report.warnings.empty());
  const TriangleMesh drum = makeDrumMesh(0.042, 0.04, 64, 13, 2, true);
  requireSameGeometry(drum, file, 0.042 * 3e-7);
  CHECK(file.boundaryEdgeCount() == 0);
  CHECK(file.bounds().hi.z - file.bounds().lo.z == Approx(0.04).epsilon(1e-7));
  CHECK(file.bounds().hi.x - file.bounds().lo.x == Approx(0.084).epsilon(1e-7));
}
