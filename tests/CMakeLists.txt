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
      $<$<BOOL:${RRRT_WITH_PYTHON}>:${Python3_EXECUTABLE}>)
  set_tests_properties(examples.installed_package PROPERTIES TIMEOUT 900)
endif()
if(RRRT_BUILD_APPS)
  add_test(NAME examples.relocated_install
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/examples/relocated_install_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
      $<$<BOOL:${RRRT_WITH_PYTHON}>:${Python3_EXECUTABLE}>)
  set_tests_properties(examples.relocated_install PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
  add_test(NAME examples.deb_package
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/examples/deb_package_test.sh ${CMAKE_BINARY_DIR}
      ${CMAKE_CURRENT_BINARY_DIR}/deb_package_test $<$<BOOL:${RRRT_WITH_PYTHON}>:${Python3_EXECUTABLE}>)
  set_tests_properties(examples.deb_package PROPERTIES TIMEOUT 600)
endif()

add_library(rrrt_test_support INTERFACE)
target_include_directories(rrrt_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(rrrt_test_support INTERFACE
  RRRT_OMPLAPP_DIR="${RRRT_OMPLAPP_DIR}"
  RRRT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  RRRT_BINARY_DIR="${CMAKE_BINARY_DIR}"
  # The default benchmark scenes the build generates (apps/CMakeLists.txt).
  RRRT_SCENES_DIR="${CMAKE_BINARY_DIR}/scenes")
if(RRRT_BUILD_APPS)
  target_compile_definitions(rrrt_test_support INTERFACE RRRT_EXE="$<TARGET_FILE:rrrt>")
endif()

# rrrt_add_test_area(AREA SOURCES files... LIBRARIES targets...): one
# GoogleTest executable for the tests of one area (tests/AREA/ mirrors the
# sources' AREA/). Test files may ask RRRT_WITH_FCL, RRRT_WITH_BULLET and RRRT_WITH_ASSIMP.
function(rrrt_add_test_area area)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBRARIES" ${ARGN})
  set(target rrrt_${area}_tests)
  list(TRANSFORM arg_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/${area}/)
  add_executable(${target} ${arg_SOURCES})
  rrrt_target_defaults(${target})
  target_link_libraries(${target} PRIVATE ${arg_LIBRARIES} rrrt_test_support GTest::gtest GTest::gtest_main)
  foreach(bridge RRRT_WITH_FCL RRRT_WITH_BULLET RRRT_WITH_ASSIMP)
    if(${bridge})
      target_compile_definitions(${target} PRIVATE ${bridge}=1)
    else()
      target_compile_definitions(${target} PRIVATE ${bridge}=0)
    endif()
  endforeach()
  if(RRRT_BUILD_APPS AND NOT RRRT_LIBRARY_TESTS_ONLY)
    add_dependencies(${target} rrrt)
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# The core's tests: what a build without any bridge runs.
set(geometry_tests
  clearance_test.cpp
  collision_backends_test.cpp
  collision_exact_test.cpp
  concurrent_queries_test.cpp
  convex_hull_test.cpp
  disp_test.cpp
  mesh_io_test.cpp
  mesh_stats_test.cpp
  off_plain_reader_test.cpp
  proximity_test.cpp
  scene_cache_test.cpp
  soup_topology_test.cpp
  triangle_distance_test.cpp)
if(RRRT_WITH_FCL)
  list(APPEND geometry_tests collision_random_test.cpp)
endif()
if(RRRT_WITH_BULLET)
  list(APPEND geometry_tests bullet_backend_test.cpp)
endif()
set(datasets_tests
  degenerate_suite_test.cpp
  path_file_test.cpp
  problem_file_test.cpp
  problem_scene_test.cpp)
if(RRRT_WITH_ASSIMP)
  # The generator centres robots on OMPL.app's origin, which takes assimp.
  list(APPEND datasets_tests scene_parameters_test.cpp)
endif()
if(RRRT_BUILD_APPS)
  # Read the scenes that the rrrt program generates, and OMPL.app's meshes.
  list(APPEND datasets_tests omplapp_collision_test.cpp scenes_test.cpp)
endif()
set(planning_tests
  base/termination_test.cpp
  space/sampling_test.cpp
  nearest/nearest_neighbors_test.cpp
  certification/certification_order_test.cpp
  certification/local_planner_test.cpp
  certification/motion_certifier_test.cpp
  retraction/contact_space_search_test.cpp
  retraction/retraction_test.cpp
  planners/portfolio_planner_test.cpp
  planners/rrrt_planner_test.cpp
  planners/tree_planner_test.cpp)
rrrt_add_test_area(geometry SOURCES ${geometry_tests} LIBRARIES rrrt_geometry)
rrrt_add_test_area(datasets SOURCES ${datasets_tests} LIBRARIES rrrt_datasets rrrt_geometry)
rrrt_add_test_area(planning SOURCES ${planning_tests} LIBRARIES rrrt_planning rrrt_datasets rrrt_geometry)

if(RRRT_BUILD_APPS)
  rrrt_add_test_area(render LIBRARIES rrrt_render SOURCES
    animation_test.cpp
    feature_edges_test.cpp
    image_test.cpp
    planning_figure_test.cpp
    render_sequence_test.cpp
    renderer_test.cpp
    tree_file_test.cpp
    video_encoder_test.cpp)
  rrrt_add_test_area(ompl LIBRARIES rrrt_ompl rrrt_planning rrrt_datasets rrrt_geometry SOURCES
    omplapp_convention_test.cpp
    omplapp_setup_test.cpp
    rrrt_as_ompl_planner_test.cpp)
  # The OMPL.app-convention loader (tests/ompl/omplapp_convention_test.cpp)
  # imports with assimp and checks with FCL itself, apart from rrrt's code.
  target_link_libraries(rrrt_ompl_tests PRIVATE assimp::assimp fcl)
  rrrt_add_test_area(apps LIBRARIES rrrt_planning rrrt_datasets rrrt_render rrrt_geometry SOURCES
    animate_command_test.cpp
    bad_input_corpus_test.cpp
    bench_command_test.cpp
    bench_resume_test.cpp
    check_cli_test.cpp
    datasets_command_test.cpp
    determinism_test.cpp
    pd_command_test.cpp
    plan_command_test.cpp
    render_command_test.cpp
    resource_limits_test.cpp
    scene_cache_cli_test.cpp
    validate_command_test.cpp)
  # Tests that read the generated scenes run after the build made them.
  if(NOT RRRT_LIBRARY_TESTS_ONLY)
    add_dependencies(rrrt_datasets_tests rrrt_scenes)
    add_dependencies(rrrt_apps_tests rrrt_scenes)
  endif()
endif()

if(RRRT_BUILD_BENCHMARKS AND RRRT_BUILD_APPS)
  find_package(benchmark REQUIRED)
  add_executable(rrrt_microbench
    bench/collision_bench.cpp
    bench/nearest_bench.cpp
    bench/proximity_bench.cpp
    bench/render_bench.cpp)
  rrrt_target_defaults(rrrt_microbench)
  target_link_libraries(rrrt_microbench PRIVATE rrrt_planning rrrt_datasets rrrt_render rrrt_geometry
    rrrt_test_support benchmark::benchmark benchmark::benchmark_main)
endif()

# The loading benchmark's baseline (papers/load_bench.py): assimp + FCL as
# OMPL.app loads a problem, built only when both bridges are.
if(RRRT_BUILD_BENCHMARKS AND RRRT_WITH_ASSIMP AND RRRT_WITH_FCL)
  add_executable(assimp_fcl_load bench/assimp_fcl_load.cpp)
  target_link_libraries(assimp_fcl_load PRIVATE assimp::assimp fcl)
endif()

# rrrt bench --engine slurm on a real single-node Slurm cluster the script
# starts and stops itself (root, Debian slurm-wlm and munge; skipped, exit
# 77, without them unless CI=true).
if(RRRT_BUILD_APPS AND NOT RRRT_LIBRARY_TESTS_ONLY)
  add_test(NAME apps.slurm_cluster
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/slurm_cluster_test.sh $<TARGET_FILE:rrrt> ${CMAKE_SOURCE_DIR}
            ${CMAKE_BINARY_DIR}/scenes)
  set_tests_properties(apps.slurm_cluster PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()

# rrrt view's page in headless Chromium, network off (skipped, exit 77,
# without chromium unless CI=true).
if(RRRT_BUILD_APPS AND NOT RRRT_LIBRARY_TESTS_ONLY AND EXISTS /usr/bin/python3)
  add_test(NAME apps.view_chromium
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/apps/view_chromium_test.py $<TARGET_FILE:rrrt>
            ${CMAKE_BINARY_DIR}/scenes ${CMAKE_CURRENT_BINARY_DIR}/view_chromium_test)
  set_tests_properties(apps.view_chromium PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()

# The README's and docs/' example commands run as shown, and their links resolve.
if(RRRT_BUILD_APPS AND Python3_Interpreter_FOUND)
  foreach(mode examples links)
    add_test(NAME docs.${mode} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/docs_test.py ${mode}
                                       $<TARGET_FILE:rrrt>)
    set_tests_properties(docs.${mode} PROPERTIES TIMEOUT 900)
  endforeach()
endif()

# The paper's reproduction command at its smallest settings (about a minute).
if(RRRT_BUILD_APPS AND Python3_Interpreter_FOUND)
  add_test(NAME papers.reproduce_smoke
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/papers/reproduce_smoke_test.py
            $<TARGET_FILE:rrrt> ${CMAKE_BINARY_DIR}/reproduce-smoke)
  set_tests_properties(papers.reproduce_smoke PROPERTIES TIMEOUT 900)
  # The results page's generator on a tiny grid.
  add_test(NAME papers.results_smoke
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/papers/results_smoke_test.py
            $<TARGET_FILE:rrrt> ${CMAKE_BINARY_DIR}/results-smoke)
  set_tests_properties(papers.results_smoke PROPERTIES TIMEOUT 300)
  if(RRRT_WITH_BULLET)
    # The validation page's generator on two generated problems, a few poses.
    add_test(NAME papers.validation_smoke
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/papers/validation_smoke_test.py
              $<TARGET_FILE:rrrt> ${CMAKE_BINARY_DIR}/validation-smoke)
    set_tests_properties(papers.validation_smoke PROPERTIES TIMEOUT 300)
  endif()
endif()

# The Python module's tests (tests/python/test_*.py, one ctest each), run by
# the interpreter the module is built for (Debian's /usr/bin/python3, whose
# numpy they need), with the module and the rrrt program from this build.
if(RRRT_WITH_PYTHON AND NOT RRRT_LIBRARY_TESTS_ONLY)
  # pip install . into a fresh virtual environment: the same CMake build, driven by setup.py.
  add_test(NAME python.pip_install
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/pip_install_test.sh ${CMAKE_SOURCE_DIR}
      ${CMAKE_CURRENT_BINARY_DIR}/pip_install_test ${Python3_EXECUTABLE} ${CMAKE_BINARY_DIR}/scenes)
  set_tests_properties(python.pip_install PROPERTIES TIMEOUT 1200)
  foreach(stem test_docs_and_example test_pictures test_problems test_queries test_stubs test_tasks)
    add_test(NAME python.${stem} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/${stem}.py)
    set_tests_properties(python.${stem} PROPERTIES TIMEOUT 600 ENVIRONMENT
      "PYTHONPATH=$<TARGET_FILE_DIR:rrrt_python>/..:${CMAKE_CURRENT_SOURCE_DIR}/python;RRRT_SOURCE_DIR=${CMAKE_SOURCE_DIR};RRRT_SCENES_DIR=${CMAKE_BINARY_DIR}/scenes;RRRT_OMPLAPP_DIR=${RRRT_OMPLAPP_DIR};RRRT_EXE=$<TARGET_FILE:rrrt>;MPLBACKEND=Agg")
  endforeach()
endif()

if(RRRT_FUZZ)
  add_subdirectory(fuzz)
endif()
