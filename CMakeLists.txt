cmake_minimum_required(VERSION 3.22)
project(rrrt VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the planner and the collision queries are the product.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(RRRT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(RRRT_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
include(cmake/sanitizers.cmake)

# Warnings on for our code only (CGAL and FCL headers are included as SYSTEM).
add_library(rrrt_warnings INTERFACE)
target_compile_options(rrrt_warnings INTERFACE -Wall -Wextra -Wpedantic)

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(assimp REQUIRED)
find_package(fcl REQUIRED)
find_package(ompl REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
# The Python module (apps/python) is built for Debian's interpreter, whose
# numpy it uses, not for a python3 found earlier on the PATH (pyenv's).
option(RRRT_BUILD_PYTHON "Build the rrrt Python module (pybind11)" ON)
if(EXISTS /usr/bin/python3)
  # An interpreter cached by an earlier configure (pyenv's, without numpy)
  # gives way to Debian's.
  set(rrrt_numpy 1)
  if(DEFINED Python3_EXECUTABLE)
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE rrrt_numpy OUTPUT_QUIET ERROR_QUIET)
  endif()
  if(NOT rrrt_numpy EQUAL 0)
    if(DEFINED Python3_EXECUTABLE)
      message(STATUS "${Python3_EXECUTABLE} cannot import numpy: the Python module is built for /usr/bin/python3")
    endif()
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built and tested for" FORCE)
  endif()
endif()
if(RRRT_BUILD_PYTHON)
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 REQUIRED CONFIG)
else()
  find_package(Python3 COMPONENTS Interpreter)
endif()
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# Public headers are included as "geometry/...", "planning/..." from the top.
set(RRRT_INCLUDE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})

# Where the shared research data sits (../shared beside the checkout).
get_filename_component(RRRT_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" ABSOLUTE)
set(RRRT_OMPLAPP_DIR "${RRRT_SHARED_DIR}/datasets/omplapp" CACHE PATH "OMPL.app problems")

add_subdirectory(geometry)
add_subdirectory(datasets)
add_subdirectory(planning)
add_subdirectory(render)
add_subdirectory(apps)
option(RRRT_BUILD_EXAMPLES "Build the examples of rrrt as a library (examples/)" ON)
if(RRRT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# cmake --install: libraries, public headers, the rrrt program, CMake package.
include(cmake/rrrt_install.cmake)

if(RRRT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Sanitizers for selected targets only (cmake/sanitizers.cmake).
rrrt_apply_sanitizer_targets()
