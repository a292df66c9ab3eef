# One GoogleTest executable per area (saves linking on 2 cores), registered
# with gtest_discover_tests. Micro-benchmarks (Google Benchmark) live in
# tests/bench and are not run by ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(rrrt_test_support INTERFACE)
target_include_directories(rrrt_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(rrrt_test_support INTERFACE
  RRRT_OMPLAPP_DIR="${RRRT_OMPLAPP_DIR}"
  RRRT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  RRRT_BINARY_DIR="${CMAKE_BINARY_DIR}"
  RRRT_EXE="$<TARGET_FILE:rrrt>"
  # The default benchmark scenes the build generates (apps/CMakeLists.txt).
  RRRT_SCENES_DIR="${CMAKE_BINARY_DIR}/scenes")

function(rrrt_add_test_area area)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  set(target rrrt_${area}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${ARGN} rrrt_test_support rrrt_warnings GTest::gtest GTest::gtest_main)
  if(NOT RRRT_LIBRARY_TESTS_ONLY)
    add_dependencies(${target} rrrt)
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

rrrt_add_test_area(geometry rrrt_geometry)
rrrt_add_test_area(datasets rrrt_datasets rrrt_geometry)
rrrt_add_test_area(planning rrrt_planning rrrt_datasets rrrt_geometry)
rrrt_add_test_area(render rrrt_render)
rrrt_add_test_area(apps rrrt_planning rrrt_datasets rrrt_render rrrt_geometry)
# Tests that read the generated scenes run after the build made them.
foreach(area datasets apps)
  if(TARGET rrrt_${area}_tests AND NOT RRRT_LIBRARY_TESTS_ONLY)
    add_dependencies(rrrt_${area}_tests rrrt_scenes)
  endif()
endforeach()

if(RRRT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*_bench.cpp)
  if(bench_sources)
    add_executable(rrrt_microbench ${bench_sources})
    target_link_libraries(rrrt_microbench PRIVATE rrrt_planning rrrt_datasets rrrt_render rrrt_geometry
      rrrt_test_support rrrt_warnings benchmark::benchmark benchmark::benchmark_main)
  endif()
endif()

if(RRRT_FUZZ)
  add_subdirectory(fuzz)
endif()
