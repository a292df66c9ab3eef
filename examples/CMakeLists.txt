# Examples of rrrt used as a library. Part of the rrrt build, and also a
# project of its own against an installed rrrt:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=/where/rrrt/is/installed
cmake_minimum_required(VERSION 3.22)
project(rrrt_examples LANGUAGES CXX)

if(NOT TARGET rrrt::planning)
  # Standalone: what another project does.
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
  endif()
  find_package(rrrt 0.1 REQUIRED)
endif()

# rrrt's own RRRT on a problem file (rrrt::planning and rrrt::datasets, no OMPL).
add_executable(rrrt_plan_example rrrt_plan_example.cpp)
target_link_libraries(rrrt_plan_example PRIVATE rrrt::planning rrrt::datasets)

# RRRT as an OMPL planner, benchmarked beside RRTConnect by OMPL's Benchmark.
add_executable(ompl_rrrt_example ompl_rrrt_example.cpp)
target_link_libraries(ompl_rrrt_example PRIVATE rrrt::ompl rrrt::datasets)

if(TARGET rrrt_warnings)
  target_link_libraries(rrrt_plan_example PRIVATE rrrt_warnings)
  target_link_libraries(ompl_rrrt_example PRIVATE rrrt_warnings)
endif()
