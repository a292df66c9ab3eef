# rrrt::datasets: problem and path files (OMPL.app's format), the paper's
# procedural benchmark scenes, the degenerate-mesh suite.
add_library(rrrt_datasets
  alpha_scene.cpp
  degenerate_suite.cpp
  flange_scene.cpp
  mesh_builders.cpp
  notch_scene.cpp
  path_file.cpp
  problem_file.cpp
  problem_scene.cpp
  scene_generator.cpp
  torus_scene.cpp)
add_library(rrrt::datasets ALIAS rrrt_datasets)
rrrt_target_defaults(rrrt_datasets)
target_include_directories(rrrt_datasets PUBLIC $<BUILD_INTERFACE:${RRRT_INCLUDE_ROOT}>)
target_link_libraries(rrrt_datasets PUBLIC rrrt_geometry)
