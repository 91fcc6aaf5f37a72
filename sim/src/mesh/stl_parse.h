// Private to the STL reader: the facets of a file before welding.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "graintwin/core/vec3.h"

namespace graintwin::sim::detail {

struct StlFacets {
  bool binary = false;
  std::string name;                  // solid name or header text
  std::vector<Vec3> corners;         // file units, 3 per facet
  std::vector<Vec3> stored_normals;  // -, as written in the file (may be zero)
  std::vector<int> lines;            // ASCII: line of each facet's 'facet' keyword
};

// Where facet t is, for messages: "line 12" (ASCII) or "triangle 7 (byte offset 434)".
std::string facetWhere(const StlFacets& facets, std::size_t t);

// Parses ASCII STL; throws InputError with line and column.
StlFacets parseAsciiStl(const std::string& text, const std::string& source);

}  // namespace graintwin::sim::detail
