#pragma once
// The exact backend's prepared scene through the scene cache
// (geometry/scene_cache.h). Internal to geometry/cgal/.
#include "geometry/cgal/exact_scene.h"
#include "geometry/scene.h"

#include <memory>

namespace rrrt::geometry::cgal {

/// ExactScene::build(scene), or the same scene mapped from the cache when
/// it holds a valid entry for these meshes (same contents, same program);
/// a scene built with the cache on is stored for the next run.
std::shared_ptr<const ExactScene> cached_exact_scene(const Scene& scene);

}  // namespace rrrt::geometry::cgal
