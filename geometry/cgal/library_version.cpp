#include "geometry/library_versions.h"

#include <CGAL/version.h>

#define RRRT_STRINGIFY_VALUE(x) #x
#define RRRT_STRINGIFY(x) RRRT_STRINGIFY_VALUE(x)

std::string rrrt::geometry::cgal::cgal_version() { return RRRT_STRINGIFY(CGAL_VERSION); }
