# One GoogleTest executable per area (saves linking on 2 cores), registered
# with gtest_discover_tests. Micro-benchmarks (Google Benchmark) live in
# tests/bench and are not run by ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

# The examples (examples/): OMPL's Benchmark runs RRRT and its log loads
# into ompl_benchmark_statistics' database (Debian ompl-demos); and the
# installed package builds the examples as a project of its own.
if(RRRT_BUILD_EXAMPLES)
  find_program(RRRT_OMPL_BENCHMARK_STATISTICS NAMES ompl_benchmark_statistics ompl_benchmark_statistics.py
    PATHS /usr/share/ompl/demos /usr/share/ompl/scripts)
  if(RRRT_OMPL_BENCHMARK_STATISTICS)
    add_test(NAME examples.ompl_benchmark_log
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/examples/ompl_benchmark_test.sh
        $<TARGET_FILE:ompl_rrrt_example> $<TARGET_FILE:rrrt> ${RRRT_OMPL_BENCHMARK_STATISTICS}
        ${CMAKE_CURRENT_BINARY_DIR}/ompl_benchmark_test)
    set_tests_properties(examples.ompl_benchmark_log PROPERTIES TIMEOUT 300)
  else()
    message(WARNING "ompl_benchmark_statistics not found (Debian package ompl-demos): test examples.ompl_benchmark_log skipped")
  endif()
  add_test(NAME examples.installed_package
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/examples/install_test.sh
      ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_test ${CMAKE_CXX_COMPILER}
      $<$<BOOL:${RRRT_BUILD_PYTHON}>:${Python3_EXECUTABLE}>)
  set_tests_properties(examples.installed_package PROPERTIES TIMEOUT 900)
endif()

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
rrrt_add_test_area(ompl rrrt_ompl rrrt_planning rrrt_datasets rrrt_geometry)
# The OMPL.app-convention loader (tests/ompl/omplapp_convention_test.cpp)
# imports with assimp and checks with FCL itself, apart from rrrt's code.
if(TARGET rrrt_ompl_tests)
  target_link_libraries(rrrt_ompl_tests PRIVATE assimp::assimp fcl)
endif()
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

# rrrt bench --engine slurm on a real single-node Slurm cluster the script
# starts and stops itself (root, Debian slurm-wlm and munge; skipped, exit
# 77, without them unless CI=true).
if(NOT RRRT_LIBRARY_TESTS_ONLY)
  add_test(NAME apps.slurm_cluster
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/slurm_cluster_test.sh $<TARGET_FILE:rrrt> ${CMAKE_SOURCE_DIR}
            ${CMAKE_BINARY_DIR}/scenes)
  set_tests_properties(apps.slurm_cluster PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()

# The paper's reproduction command at its smallest settings (about a minute).
if(Python3_Interpreter_FOUND)
  add_test(NAME papers.reproduce_smoke
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/papers/reproduce_smoke_test.py
            $<TARGET_FILE:rrrt> ${CMAKE_BINARY_DIR}/reproduce-smoke)
  set_tests_properties(papers.reproduce_smoke PROPERTIES TIMEOUT 900)
endif()

# The Python module's tests (tests/python/test_*.py, one ctest each), run by
# the interpreter the module is built for (Debian's /usr/bin/python3, whose
# numpy they need), with the module and the rrrt program from this build.
if(RRRT_BUILD_PYTHON AND NOT RRRT_LIBRARY_TESTS_ONLY)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file ${python_tests})
    get_filename_component(stem ${file} NAME_WE)
    add_test(NAME python.${stem} COMMAND ${Python3_EXECUTABLE} ${file})
    set_tests_properties(python.${stem} PROPERTIES TIMEOUT 600 ENVIRONMENT
      "PYTHONPATH=$<TARGET_FILE_DIR:rrrt_python>:${CMAKE_CURRENT_SOURCE_DIR}/python;RRRT_SOURCE_DIR=${CMAKE_SOURCE_DIR};RRRT_SCENES_DIR=${CMAKE_BINARY_DIR}/scenes;RRRT_OMPLAPP_DIR=${RRRT_OMPLAPP_DIR};RRRT_EXE=$<TARGET_FILE:rrrt>;MPLBACKEND=Agg")
  endforeach()
endif()

if(RRRT_FUZZ)
  add_subdirectory(fuzz)
endif()
