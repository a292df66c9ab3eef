#include "geometry/library_versions.h"

#include <fcl/config.h>

std::string rrrt::geometry::fcl::fcl_version() { return FCL_VERSION; }
