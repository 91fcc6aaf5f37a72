// Reading STL: the flavour from the size, binary facets, and the common checks and welding.
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "graintwin/core/error.h"
#include "graintwin/sim/mesh/stl.h"
#include "stl_parse.h"

namespace graintwin::sim {

namespace detail {

std::string facetWhere(const StlFacets& facets, std::size_t t) {
  if (!facets.binary) return "line " + std::to_string(facets.lines[t]);
  return "triangle " + std::to_string(t) + " (byte offset " + std::to_string(84 + 50 * t) + ")";
}

}  // namespace detail

namespace {

// A location naming only the file.
InputLocation inFile(const std::string& file) {
  return {file, 0, 0, ""};
}

using detail::StlFacets;

constexpr std::uint64_t kHeader = 84;  // 80-byte header + uint32 triangle count
constexpr std::uint64_t kRecord = 50;  // normal, 3 vertices (12 float32) + uint16 attribute

std::uint32_t readU32(const char* p) {
  const auto* b = reinterpret_cast<const unsigned char*>(p);
  return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 |
         std::uint32_t(b[3]) << 24;
}

double readF32(const char* p) {
  const std::uint32_t bits = readU32(p);  // little-endian, whatever the host
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

bool startsWithSolid(const std::string& bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
  if (bytes.size() - i < 5) return false;
  for (int k = 0; k < 5; ++k)
    if (std::tolower(static_cast<unsigned char>(bytes[i + k])) != "solid"[k]) return false;
  return true;
}

// Text only: no control characters other than white space (binary floats always hold some).
bool isText(const std::string& bytes) {
  for (unsigned char c : bytes)
    if ((c < 0x20 && !std::isspace(c)) || c == 0x7f) return false;
  return true;
}

std::string trimmedHeader(const std::string& bytes) {
  std::string h = bytes.substr(0, 80);
  const std::size_t end = h.find('\0');
  if (end != std::string::npos) h.resize(end);
  while (!h.empty() && std::isspace(static_cast<unsigned char>(h.back()))) h.pop_back();
  return h;
}

StlFacets parseBinary(const std::string& bytes, const std::string& source) {
  const InputLocation where{source, 0, 0, ""};
  const std::uint64_t size = bytes.size();
  GT_REQUIRE_INPUT(size >= kHeader, where,
                   "file has " + std::to_string(size) +
                       " bytes: too short for binary STL (84-byte header) and not ASCII STL "
                       "(does not start with 'solid' followed by text)");
  const std::uint64_t n = readU32(bytes.data() + 80);
  const std::uint64_t expected = kHeader + kRecord * n;
  if (size != expected) {
    std::string msg = "binary STL declares " + std::to_string(n) +
                      " triangles, which take 84 + 50 x " + std::to_string(n) + " = " +
                      std::to_string(expected) + " bytes, but the file has " +
                      std::to_string(size) + " bytes";
    if (size < expected) {
      const std::uint64_t t = (size - kHeader) / kRecord;
      msg += ": truncated at triangle " + std::to_string(t) + " (byte offset " +
             std::to_string(kHeader + kRecord * t) + ")";
    } else {
      msg += ": " + std::to_string(size - expected) +
             " bytes beyond the last triangle (wrong triangle count?)";
    }
    GT_INPUT_ERROR(where, msg);
  }
  GT_REQUIRE_INPUT(n > 0, where, "binary STL declares 0 triangles: expected at least one");
  StlFacets out;
  out.binary = true;
  out.name = trimmedHeader(bytes);
  out.corners.reserve(3 * n);
  out.stored_normals.reserve(n);
  static const char* const kAxis = "xyz";
  for (std::uint64_t t = 0; t < n; ++t) {
    const char* rec = bytes.data() + kHeader + kRecord * t;
    out.stored_normals.push_back({readF32(rec), readF32(rec + 4), readF32(rec + 8)});
    for (int k = 0; k < 3; ++k) {
      double c[3];
      for (int a = 0; a < 3; ++a) {
        const std::uint64_t offset = kHeader + kRecord * t + 12 + 12 * k + 4 * a;
        c[a] = readF32(bytes.data() + offset);
        GT_REQUIRE_INPUT(std::isfinite(c[a]), where,
                         "triangle " + std::to_string(t) + " (byte offset " +
                             std::to_string(kHeader + kRecord * t) + "): vertex " +
                             std::to_string(k + 1) + " " + kAxis[a] + " is " +
                             (std::isnan(c[a]) ? "NaN" : "infinite") + " (at byte offset " +
                             std::to_string(offset) + "): coordinates must be finite numbers");
      }
      out.corners.push_back({c[0], c[1], c[2]});
    }
  }
  return out;
}

StlFacets parseFacets(const std::string& bytes, const std::string& source) {
  const bool solid = startsWithSolid(bytes);
  if (solid && isText(bytes)) return detail::parseAsciiStl(bytes, source);
  // ASCII saved with a UTF-8 byte-order mark.
  if (bytes.compare(0, 3, "\xEF\xBB\xBF") == 0) {
    const std::string text = bytes.substr(3);
    if (startsWithSolid(text) && isText(text)) return detail::parseAsciiStl(text, source);
  }
  try {
    return parseBinary(bytes, source);
  } catch (const InputError& e) {
    if (!solid) throw;
    // Starts like ASCII but holds non-text bytes, so it was read as binary: say so.
    GT_INPUT_ERROR(e.location(), e.detail() +
                                     " (the file starts with 'solid' but holds non-text bytes, "
                                     "so it was read as binary STL)");
  }
}

std::string readWholeFile(const std::string& path) {
  const InputLocation where{path, 0, 0, ""};
  std::error_code ec;
  GT_REQUIRE_INPUT(std::filesystem::exists(path, ec), where, "STL file not found");
  GT_REQUIRE_INPUT(!std::filesystem::is_directory(path, ec), where,
                   "is a directory, expected an STL file");
  std::ifstream in(path, std::ios::binary);
  GT_REQUIRE_INPUT(in.good(), where, std::string("cannot open STL file: ") + std::strerror(errno));
  std::ostringstream buf;
  buf << in.rdbuf();
  GT_REQUIRE_INPUT(!in.bad(), where, "cannot read STL file");
  return std::move(buf).str();
}

void checkNormals(const StlFacets& facets, const TriangleMesh& mesh,
                  const std::vector<std::int64_t>& dropped, StlReport& report) {
  // Facet t of the file is mesh triangle t - (number of dropped facets before t).
  std::size_t skip = 0;
  std::string first;
  for (std::size_t t = 0, m = 0; t < facets.stored_normals.size(); ++t) {
    if (skip < dropped.size() && dropped[skip] == std::int64_t(t)) {
      ++skip;
      continue;
    }
    const Vec3& stored = facets.stored_normals[t];
    if (dot(stored, mesh.normal(std::int32_t(m++))) < 0) {
      if (report.normal_mismatches++ == 0) first = detail::facetWhere(facets, t);
    }
  }
  if (report.normal_mismatches > 0)
    report.warnings.push_back(std::to_string(report.normal_mismatches) +
                              " facets store a normal opposite to their vertex winding (first: " +
                              first + "); the winding defines the normals");
}

}  // namespace

TriangleMesh parseStl(const std::string& bytes, const std::string& source, double unit_to_m,
                      StlReport* report) {
  GT_REQUIRE_INPUT(
      std::isfinite(unit_to_m) && unit_to_m > 0, inFile(source),
      "STL unit must be a positive length in m (1e-3 for mm), got " + std::to_string(unit_to_m));
  StlFacets facets = parseFacets(bytes, source);
  const std::size_t n = facets.corners.size() / 3;
  GT_REQUIRE_INPUT(n > 0, inFile(source),
                   "ASCII STL has no facets: expected at least one 'facet normal ...' block");
  for (Vec3& p : facets.corners) p *= unit_to_m;
  std::vector<std::int64_t> dropped;
  StlReport local;
  StlReport& r = report ? *report : local;
  r = StlReport{};
  r.binary = facets.binary;
  r.name = facets.name;
  r.facets = std::int64_t(n);
  TriangleMesh mesh = TriangleMesh::fromSoup(facets.corners, WeldOptions{}, source, &dropped);
  r.degenerate_dropped = std::int64_t(dropped.size());
  for (std::int64_t t : dropped)
    r.warnings.push_back("dropped degenerate (zero-area) facet at " +
                         detail::facetWhere(facets, std::size_t(t)));
  GT_REQUIRE_INPUT(mesh.triangleCount() > 0, inFile(source),
                   "all " + std::to_string(n) + " facets are degenerate (zero area)");
  checkNormals(facets, mesh, dropped, r);
  return mesh;
}

TriangleMesh readStl(const std::string& path, double unit_to_m, StlReport* report) {
  return parseStl(readWholeFile(path), path, unit_to_m, report);
}

}  // namespace graintwin::sim
