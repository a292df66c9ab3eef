# rrrt::geometry: meshes, poses, DISP, the collision backends.
# Only geometry/cgal/*.cpp include CGAL, geometry/fcl/*.cpp FCL, geometry/assimp/*.cpp assimp.
file(GLOB RRRT_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB RRRT_GEOMETRY_CGAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cgal/*.cpp)
file(GLOB RRRT_GEOMETRY_FCL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fcl/*.cpp)
file(GLOB RRRT_GEOMETRY_ASSIMP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/assimp/*.cpp)

add_library(rrrt_geometry ${RRRT_GEOMETRY_SOURCES} ${RRRT_GEOMETRY_CGAL_SOURCES} ${RRRT_GEOMETRY_FCL_SOURCES} ${RRRT_GEOMETRY_ASSIMP_SOURCES})
add_library(rrrt::geometry ALIAS rrrt_geometry)
target_include_directories(rrrt_geometry PUBLIC $<BUILD_INTERFACE:${RRRT_INCLUDE_ROOT}>)
target_link_libraries(rrrt_geometry
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE $<BUILD_INTERFACE:rrrt_warnings> CGAL::CGAL assimp::assimp fcl)
