#include "geometry/library_versions.h"

#include <assimp/version.h>

std::string rrrt::geometry::assimp::assimp_version() {
  return std::to_string(aiGetVersionMajor()) + "." + std::to_string(aiGetVersionMinor()) + "." +
         std::to_string(aiGetVersionPatch());
}
