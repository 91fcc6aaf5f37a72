// Writing STL, binary (float32, little-endian) and ASCII (17 significant digits), atomically.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "graintwin/core/atomic_file.h"
#include "graintwin/core/error.h"
#include "graintwin/sim/mesh/stl.h"

namespace graintwin::sim {

namespace {

void putU32(std::string& out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(char((v >> (8 * k)) & 0xff));
}

void putF32(std::string& out, double v) {
  const float f = static_cast<float>(v);
  std::uint32_t bits;
  std::memcpy(&bits, &f, 4);
  putU32(out, bits);
}

void putVec(std::string& out, const Vec3& v) {
  putF32(out, v.x);
  putF32(out, v.y);
  putF32(out, v.z);
}

void appendVec(std::string& out, const char* prefix, const Vec3& v) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s %.17g %.17g %.17g\n", prefix, v.x, v.y, v.z);
  out += buf;
}

void checkUnit(double unit_to_m) {
  if (!(unit_to_m > 0) || !std::isfinite(unit_to_m))
    throw Error("STL unit must be a positive length in m, got " + std::to_string(unit_to_m),
                GT_CODE_LOCATION);
}

}  // namespace

void writeStlBinary(const std::string& path, const TriangleMesh& mesh, double unit_to_m,
                    const std::string& header) {
  checkUnit(unit_to_m);
  GT_ASSERT(mesh.triangleCount() <= 0xffffffffull);
  std::string out;
  out.reserve(84 + 50 * mesh.triangleCount());
  // A binary header must not start with "solid", or naive readers take it for ASCII.
  std::string head = header.substr(0, 80);
  if (head.compare(0, 5, "solid") == 0) head[0] = 'S';
  head.resize(80, ' ');
  out += head;
  putU32(out, std::uint32_t(mesh.triangleCount()));
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    putVec(out, mesh.normal(std::int32_t(t)));
    for (std::int32_t v : mesh.triangle(std::int32_t(t))) putVec(out, mesh.vertex(v) / unit_to_m);
    out.push_back(0);
    out.push_back(0);
  }
  writeFileAtomically(path, out);
}

void writeStlAscii(const std::string& path, const TriangleMesh& mesh, double unit_to_m,
                   const std::string& name) {
  checkUnit(unit_to_m);
  std::string out = "solid " + name + "\n";
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    appendVec(out, "  facet normal", mesh.normal(std::int32_t(t)));
    out += "    outer loop\n";
    for (std::int32_t v : mesh.triangle(std::int32_t(t)))
      appendVec(out, "      vertex", mesh.vertex(v) / unit_to_m);
    out += "    endloop\n  endfacet\n";
  }
  out += "endsolid " + name + "\n";
  writeFileAtomically(path, out);
}

}  // namespace graintwin::sim
