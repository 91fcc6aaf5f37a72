// Sphere beds as CSV files (bench/data/): one sphere a row, `id,x_m,y_m,z_m,radius_m`, lines
// starting with '#' are comments, the first other line is that header.
#pragma once

#include <string>
#include <vector>

#include "graintwin/core/vec3.h"

namespace graintwin::bench {

struct BedSphere {
  long long id = 0;   // -, as written in the file
  Vec3 position;      // m
  double radius = 0;  // m, > 0
};

// Reads `path`. Throws InputError naming the file, line and column of a missing or wrong
// header, a row with other than five fields, a number that does not parse, a radius <= 0 or a
// coordinate that is not finite.
std::vector<BedSphere> readBedCsv(const std::string& path);

}  // namespace graintwin::bench
