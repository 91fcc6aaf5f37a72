// STL files, binary and ASCII, in and out.
//
// Reading detects the flavour from the size, not from the first word: a binary file is
// 84 + 50 n bytes for the n triangles its header declares, and binary headers may well start
// with "solid". A file of any other size is ASCII when it starts with "solid" and holds text
// only; otherwise it is a binary file of the wrong size (truncated, or a wrong count).
// Coordinates are multiplied by `unit_to_m` (1e-3 for a file in mm) and welded
// (TriangleMesh::fromSoup). Normals stored in the file are only compared with the winding,
// which defines the mesh's normals.
//
// Errors are graintwin::InputError located in the file: line and column for ASCII; for binary,
// the message names the triangle index and its byte offset. Refused: a missing or unreadable
// file, a binary size that does not match the triangle count, no triangles, a NaN or infinite
// coordinate, ASCII syntax errors, an edge shared by more than two triangles. Degenerate
// (zero-area) facets are dropped with a warning (StlReport), not refused: CAD exports often
// carry a few slivers, and a zero-area facet adds no surface.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "graintwin/sim/mesh/triangle_mesh.h"

namespace graintwin::sim {

// What readStl found besides the mesh.
struct StlReport {
  bool binary = false;                  // flavour detected
  std::string name;                     // ASCII solid name or the binary header (trimmed)
  std::int64_t facets = 0;              // facets in the file
  std::int64_t degenerate_dropped = 0;  // zero-area facets dropped
  std::int64_t normal_mismatches = 0;   // facets whose stored normal opposes their winding
  std::vector<std::string> warnings;    // one line each, with locations
};

// Reads a binary or ASCII STL file; coordinates in the file times `unit_to_m` give metres.
TriangleMesh readStl(const std::string& path, double unit_to_m, StlReport* report = nullptr);

// The same from the file's bytes; `source` names it in errors.
TriangleMesh parseStl(const std::string& bytes, const std::string& source, double unit_to_m,
                      StlReport* report = nullptr);

// Writes `mesh` as binary STL, coordinates divided by `unit_to_m` (1e-3 writes mm), normals
// from the winding. Atomic: written to a temporary file, then renamed onto `path`. Binary STL
// stores float, so coordinates round to about 6e-8 relative.
void writeStlBinary(const std::string& path, const TriangleMesh& mesh, double unit_to_m = 1.0,
                    const std::string& header = "graintwin binary STL");

// Writes `mesh` as ASCII STL with 17 significant digits (exact round trip). Atomic.
void writeStlAscii(const std::string& path, const TriangleMesh& mesh, double unit_to_m = 1.0,
                   const std::string& name = "graintwin");

}  // namespace graintwin::sim
