#include "graintwin/sim/output/vtk_writer.h"

#include <bit>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "graintwin/core/atomic_file.h"
#include "graintwin/core/error.h"
#include "graintwin/sim/output/number_format.h"

namespace graintwin::sim {

static_assert(std::endian::native == std::endian::little, "VTK files are written little-endian");

namespace {

const char* kHeader =
    "<?xml version=\"1.0\"?>\n"
    "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
    "header_type=\"UInt64\">\n";

// One inline binary DataArray: base64 of [UInt64 byte count][data].
void dataArray(std::ostringstream& out, const char* type, const char* name, int components,
               const void* data, size_t bytes) {
  std::string block(sizeof(std::uint64_t) + bytes, '\0');
  const std::uint64_t count = bytes;
  std::memcpy(block.data(), &count, sizeof count);
  if (bytes > 0) std::memcpy(block.data() + sizeof count, data, bytes);
  out << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\""
      << components << "\" format=\"binary\">\n          " << base64(block.data(), block.size())
      << "\n        </DataArray>\n";
}

template <class T>
void dataArray(std::ostringstream& out, const char* type, const char* name, int components,
               const std::vector<T>& values) {
  dataArray(out, type, name, components, values.data(), values.size() * sizeof(T));
}

// Offsets 1..n and connectivity 0..n-1: one vertex cell per point.
void vertexCells(std::ostringstream& out, size_t n) {
  std::vector<std::int64_t> connectivity(n), offsets(n);
  for (size_t i = 0; i < n; ++i) {
    connectivity[i] = static_cast<std::int64_t>(i);
    offsets[i] = static_cast<std::int64_t>(i + 1);
  }
  out << "      <Verts>\n";
  dataArray(out, "Int64", "connectivity", 1, connectivity);
  dataArray(out, "Int64", "offsets", 1, offsets);
  out << "      </Verts>\n";
}

void polygonCells(std::ostringstream& out, const PolyMesh& mesh) {
  std::vector<std::int64_t> connectivity, offsets;
  for (const auto& poly : mesh.polys) {
    connectivity.insert(connectivity.end(), poly.begin(), poly.end());
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
  }
  out << "      <Polys>\n";
  dataArray(out, "Int64", "connectivity", 1, connectivity);
  dataArray(out, "Int64", "offsets", 1, offsets);
  out << "      </Polys>\n";
}

std::string xmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

// Text safe inside an XML comment (no "--").
std::string commentText(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '-' && !out.empty() && out.back() == '-') out += ' ';
    out += c;
  }
  if (!out.empty() && out.back() == '-') out += ' ';
  return out;
}

std::string stepName(const char* prefix, std::int64_t step) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%09lld.vtp", prefix, static_cast<long long>(step));
  return name;
}

}  // namespace

std::string base64(const void* data, size_t bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((bytes + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes; i += 3) {
    const unsigned v = (p[i] << 16) | (p[i + 1] << 8) | p[i + 2];
    for (int s = 18; s >= 0; s -= 6) out += kAlphabet[(v >> s) & 63];
  }
  if (i < bytes) {
    const unsigned v = (p[i] << 16) | (i + 1 < bytes ? p[i + 1] << 8 : 0);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string particlesVtp(const Snapshot& s) {
  const size_t n = s.position.size();
  std::ostringstream out;
  out << kHeader << "  <PolyData>\n    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
      << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  out << "      <FieldData>\n";
  dataArray(out, "Float64", "TimeValue", 1, &s.time, sizeof s.time);
  out << "      </FieldData>\n";
  out << "      <Points>\n";
  dataArray(out, "Float64", "position", 3, s.position);
  out << "      </Points>\n";
  out << "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  dataArray(out, "Float64", "radius", 1, s.radius);
  dataArray(out, "Float64", "velocity", 3, s.velocity);
  dataArray(out, "Float64", "angular_velocity", 3, s.omega);
  dataArray(out, "Int64", "id", 1, s.id);
  dataArray(out, "Int32", "material", 1, s.material);
  out << "      </PointData>\n";
  vertexCells(out, n);
  out << "    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return out.str();
}

std::string wallsVtp(const PolyMesh& mesh, const std::vector<std::string>& names) {
  std::ostringstream out;
  out << kHeader << "  <!-- walls (cell data \"wall\" is the index):";
  for (size_t w = 0; w < names.size(); ++w)
    out << " " << w << " = " << commentText(names[w]) << ";";
  out << " -->\n";
  out << "  <PolyData>\n    <Piece NumberOfPoints=\"" << mesh.points.size()
      << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\""
      << mesh.polys.size() << "\">\n";
  out << "      <Points>\n";
  dataArray(out, "Float64", "position", 3, mesh.points);
  out << "      </Points>\n";
  out << "      <CellData Scalars=\"wall\">\n";
  dataArray(out, "Int32", "wall", 1, mesh.wall);
  out << "      </CellData>\n";
  polygonCells(out, mesh);
  out << "    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return out.str();
}

std::string pvdCollection(const std::vector<PvdEntry>& entries) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" "
         "byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const auto& e : entries)
    out << "    <DataSet timestep=\"" << formatDouble(e.time) << "\" part=\"0\" file=\""
        << xmlEscape(e.file) << "\"/>\n";
  out << "  </Collection>\n</VTKFile>\n";
  return out.str();
}

VtkSeriesWriter::VtkSeriesWriter(std::string directory) : directory_(std::move(directory)) {
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec) throw Error("cannot create " + directory_ + ": " + ec.message(), GT_CODE_LOCATION);
}

void VtkSeriesWriter::write(const Snapshot& snapshot, std::int64_t step,
                            const std::vector<WallState>& walls,
                            const std::vector<MeshWallState>& meshes, const Vec3& lo,
                            const Vec3& hi) {
  const std::string particles = stepName("particles", step);
  writeFileAtomically(directory_ + "/" + particles, particlesVtp(snapshot));
  PolyMesh mesh;
  std::vector<std::string> names;
  for (size_t w = 0; w < walls.size(); ++w) {
    if (!walls[w].removed)  // a removed wall keeps its index (and name), not its surface
      appendWallMesh(walls[w].def, static_cast<std::int32_t>(w), lo, hi, mesh);
    names.push_back(walls[w].def.name);
  }
  for (size_t m = 0; m < meshes.size(); ++m) {
    if (!meshes[m].removed)
      appendMeshWall(meshes[m], static_cast<std::int32_t>(walls.size() + m), mesh);
    names.push_back(meshes[m].def.name);
  }
  const std::string wall_file = stepName("walls", step);
  writeFileAtomically(directory_ + "/" + wall_file, wallsVtp(mesh, names));
  particles_.push_back({snapshot.time, particles});
  walls_.push_back({snapshot.time, wall_file});
  writeFileAtomically(directory_ + "/particles.pvd", pvdCollection(particles_));
  writeFileAtomically(directory_ + "/walls.pvd", pvdCollection(walls_));
}

bool VtkSeriesWriter::adopt(double time, std::int64_t step) {
  const std::string particles = stepName("particles", step);
  if (!std::filesystem::exists(directory_ + "/" + particles)) return false;
  particles_.push_back({time, particles});
  walls_.push_back({time, stepName("walls", step)});
  return true;
}

void VtkSeriesWriter::writeCollections() const {
  writeFileAtomically(directory_ + "/particles.pvd", pvdCollection(particles_));
  writeFileAtomically(directory_ + "/walls.pvd", pvdCollection(walls_));
}

}  // namespace graintwin::sim
