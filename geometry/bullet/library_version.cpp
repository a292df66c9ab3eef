#include "geometry/library_versions.h"

#include <LinearMath/btScalar.h>

std::string rrrt::geometry::bullet::bullet_version() {
  const int v = btGetVersion();  // the library's, e.g. 324 for 3.24
  return std::to_string(v / 100) + "." + std::to_string(v % 100) +
         (btIsDoublePrecision() ? " (double precision)" : " (single precision)");
}
