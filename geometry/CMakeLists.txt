# rrrt::geometry: meshes, poses, DISP, the collision backends. Only
# geometry/cgal/ includes CGAL, geometry/fcl/ FCL, geometry/bullet/ Bullet,
# geometry/assimp/ assimp.
set(geometry_sources
  atomic_file.cpp
  backend_input.cpp
  collision_backend.cpp
  collision_backend_factory.cpp
  contact_constraint.cpp
  disp.cpp
  huge_pages.cpp
  library_versions.cpp
  mesh.cpp
  mesh_cache.cpp
  mesh_file_text.cpp
  mesh_io.cpp
  mesh_stats.cpp
  module_path.cpp
  obj_file_check.cpp
  off_file_check.cpp
  off_plain_reader.cpp
  ply_file_check.cpp
  ply_header.cpp
  pose.cpp
  scene_cache.cpp
  stl_file_check.cpp
  triangle_distance.cpp)
# The exact backend: a handful of medium-sized CGAL translation units, so
# two cores build them in parallel.
set(geometry_cgal_sources
  cgal/brute_force_collision.cpp
  cgal/cgal_backend.cpp
  cgal/contact_features.cpp
  cgal/convex_hull.cpp
  cgal/exact_collinear.cpp
  cgal/exact_collision.cpp
  cgal/exact_proximity.cpp
  cgal/exact_reference.cpp
  cgal/exact_scene.cpp
  cgal/exact_scene_cache.cpp
  cgal/exact_shapes.cpp
  cgal/library_version.cpp
  cgal/mesh_readers.cpp
  cgal/obb_tree.cpp
  cgal/proximity_scene.cpp
  cgal/soup_topology.cpp
  cgal/stock_cgal_collision.cpp)

add_library(rrrt_geometry ${geometry_sources} ${geometry_cgal_sources})
add_library(rrrt::geometry ALIAS rrrt_geometry)
rrrt_target_defaults(rrrt_geometry)
target_include_directories(rrrt_geometry PUBLIC $<BUILD_INTERFACE:${RRRT_INCLUDE_ROOT}>)
target_link_libraries(rrrt_geometry PUBLIC Eigen3::Eigen Threads::Threads PRIVATE CGAL::CGAL ${CMAKE_DL_LIBS})
# fast_float (header-only) parses the numbers of mesh files.
find_package(FastFloat REQUIRED)
target_link_libraries(rrrt_geometry PRIVATE $<BUILD_INTERFACE:FastFloat::fast_float>)

# The COLLADA reader (assimp): a bridge that a build can leave out
# (RRRT_WITH_ASSIMP).
if(RRRT_WITH_ASSIMP)
  target_sources(rrrt_geometry PRIVATE assimp/collada_reader.cpp assimp/library_version.cpp)
  target_link_libraries(rrrt_geometry PRIVATE assimp::assimp)
endif()

# The approximate backends (FCL, Bullet): modules that make_collision_backend
# opens on first use (geometry/backend_module.h), so a process on the exact
# backend never loads FCL or Bullet; a build can leave them out
# (RRRT_WITH_FCL, RRRT_WITH_BULLET). Each takes from rrrt_geometry's archive
# the few pieces its backend uses (the backend interface, the input checks).
rrrt_module(fcl RRRT_WITH_FCL rrrt_planning collision_backend_factory.cpp fcl/fcl_backend.cpp rrrt_geometry fcl)
rrrt_module(bullet RRRT_WITH_BULLET rrrt_planning collision_backend_factory.cpp bullet/bullet_backend.cpp
  rrrt_geometry ${RRRT_BULLET_LIBRARIES})
if(RRRT_WITH_BULLET)
  # Bullet's double-precision build.
  target_compile_definitions(rrrt_bullet PRIVATE BT_USE_DOUBLE_PRECISION)
  target_include_directories(rrrt_bullet SYSTEM PRIVATE ${RRRT_BULLET_INCLUDE_DIR})
endif()
rrrt_bridge_definition(RRRT_WITH_FCL collision_backend_factory.cpp library_versions.cpp)
rrrt_bridge_definition(RRRT_WITH_BULLET collision_backend_factory.cpp library_versions.cpp)
rrrt_bridge_definition(RRRT_WITH_ASSIMP mesh_io.cpp library_versions.cpp)
