#pragma once
// The seam between make_collision_backend and the approximate backends'
// modules, rrrt_fcl and rrrt_bullet. FCL and Bullet, and what they bring
// (octomap, libccd), would cost every process start and its memory if
// linked in: so each backend is a module of its own, opened with dlopen by
// the first backend of its kind a process makes or by `rrrt --version`. A
// process on the exact backend never maps them.
//
// Internal to geometry/ (not installed: the modules are, this header is not).
#include "geometry/collision_backend.h"
#include "geometry/scene.h"

#include <string>

namespace rrrt::geometry {

/// The module's backend over `scene`; throws what make_collision_backend
/// documents. The caller owns the result.
using MakeBackendEntryPoint = CollisionBackend* (*)(const Scene* scene);
/// The backend library's version text.
using BackendVersionEntryPoint = void (*)(std::string* out);

}  // namespace rrrt::geometry
