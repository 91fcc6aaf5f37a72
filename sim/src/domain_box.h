// Private to sim: whether a point lies in an axis-aligned box (the domain, as the engine's
// blow-up check sees it), and a point as messages print it.
#pragma once

#include <sstream>
#include <string>

#include "graintwin/core/vec3.h"

namespace graintwin::sim {

inline bool inside(const Vec3& x, const Vec3& lo, const Vec3& hi) {
  return x.x >= lo.x && x.x <= hi.x && x.y >= lo.y && x.y <= hi.y && x.z >= lo.z && x.z <= hi.z;
}

inline std::string vecText(const Vec3& v) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return s.str();
}

}  // namespace graintwin::sim
