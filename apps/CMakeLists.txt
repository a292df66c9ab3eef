# What the front ends share (the rrrt program and the Python module):
# option parsing, figure options, planning runs by planner name, the
# validation of approximate backends. Plain interfaces over the libraries;
# no second implementation of anything.
# The revision, captured at build time (not read from the checkout when
# the program runs): a header rewritten only when the revision changes.
set(RRRT_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_target(rrrt_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${RRRT_GENERATED_DIR}/rrrt_revision.h
          -P ${CMAKE_SOURCE_DIR}/cmake/rrrt_revision.cmake
  BYPRODUCTS ${RRRT_GENERATED_DIR}/rrrt_revision.h
  COMMENT "Reading the revision")

add_library(rrrt_frontend STATIC
  common/args.cpp
  common/backend_validation.cpp
  common/build_info.cpp
  common/install_layout.cpp
  common/animation.cpp
  common/figure_options.cpp
  common/plan_run.cpp
  common/scene_viewer.cpp)
rrrt_target_defaults(rrrt_frontend)
target_include_directories(rrrt_frontend PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rrrt_frontend PUBLIC rrrt_ompl rrrt_planning rrrt_datasets rrrt_geometry rrrt_render)
add_dependencies(rrrt_frontend rrrt_revision)
set_property(SOURCE common/build_info.cpp APPEND PROPERTY COMPILE_DEFINITIONS RRRT_VERSION="${PROJECT_VERSION}")
set_property(SOURCE common/build_info.cpp APPEND PROPERTY INCLUDE_DIRECTORIES ${RRRT_GENERATED_DIR})

# rrrt view's pages inline three.js (Debian's libjs-three) and their own
# template and script: compiled into rrrt_frontend (cmake/rrrt_embed.cmake),
# so an installed rrrt, or the Python module, needs nothing at run time.
set(RRRT_THREE_JS_DIR /usr/share/javascript/three CACHE PATH "three.js r111 (Debian's libjs-three)")
set(rrrt_embedded
  three_js ${RRRT_THREE_JS_DIR}/three.min.js
  orbit_controls ${RRRT_THREE_JS_DIR}/examples/js/controls/OrbitControls.js
  viewer_html ${CMAKE_CURRENT_SOURCE_DIR}/common/viewer/viewer.html
  viewer_js ${CMAKE_CURRENT_SOURCE_DIR}/common/viewer/viewer.js)
while(rrrt_embedded)
  list(POP_FRONT rrrt_embedded symbol input)
  if(NOT EXISTS ${input})
    message(FATAL_ERROR "${input} is missing: install Debian's libjs-three (bash .ci/install-deps.sh) or set RRRT_THREE_JS_DIR")
  endif()
  set(cpp ${RRRT_GENERATED_DIR}/embedded_${symbol}.cpp)
  add_custom_command(OUTPUT ${cpp}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${input} -DOUT=${cpp} -DSYMBOL=${symbol} -P ${CMAKE_SOURCE_DIR}/cmake/rrrt_embed.cmake
    DEPENDS ${input} ${CMAKE_SOURCE_DIR}/cmake/rrrt_embed.cmake
    COMMENT "Embedding ${input}")
  target_sources(rrrt_frontend PRIVATE ${cpp})
endwhile()

# The rrrt program: one file per sub-command under rrrt/commands/, each
# registering itself, so adding a command touches no shared file; the
# benchmark runner (rrrt bench) in rrrt/bench/.
add_executable(rrrt
  rrrt/main.cpp
  rrrt/command.cpp
  rrrt/progress.cpp
  rrrt/subprocess.cpp
  rrrt/commands/bench.cpp
  rrrt/commands/check.cpp
  rrrt/commands/datasets.cpp
  rrrt/commands/mesh_info.cpp
  rrrt/commands/pd.cpp
  rrrt/commands/plan.cpp
  rrrt/commands/render.cpp
  rrrt/commands/validate.cpp
  rrrt/commands/validate_report.cpp
  rrrt/commands/view.cpp
  rrrt/bench/collect.cpp
  rrrt/bench/engine_local.cpp
  rrrt/bench/engine_slurm.cpp
  rrrt/bench/json.cpp
  rrrt/bench/modes.cpp
  rrrt/bench/plan.cpp
  rrrt/bench/report.cpp
  rrrt/bench/warm_cache.cpp)
rrrt_target_defaults(rrrt)
target_include_directories(rrrt PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rrrt PRIVATE rrrt_frontend)

# The data the programs read at run time (the bench plots' script), in
# PREFIX/share/rrrt once installed and in the same place of the build tree.
include(GNUInstallDirs)
set(RRRT_DATA_DIR ${CMAKE_INSTALL_DATADIR}/rrrt)
configure_file(${CMAKE_SOURCE_DIR}/papers/plot_bench.py ${CMAKE_BINARY_DIR}/${RRRT_DATA_DIR}/plot_bench.py COPYONLY)
install(PROGRAMS ${CMAKE_SOURCE_DIR}/papers/plot_bench.py DESTINATION ${RRRT_DATA_DIR})
configure_file(${CMAKE_SOURCE_DIR}/papers/plot_validation.py ${CMAKE_BINARY_DIR}/${RRRT_DATA_DIR}/plot_validation.py
  COPYONLY)
install(PROGRAMS ${CMAKE_SOURCE_DIR}/papers/plot_validation.py DESTINATION ${RRRT_DATA_DIR})
set_property(SOURCE common/install_layout.cpp APPEND PROPERTY COMPILE_DEFINITIONS RRRT_DATA_DIR="${RRRT_DATA_DIR}")

# The paper's four benchmark scenes at their default parameters (notch at
# scale 0.95), generated into ${CMAKE_BINARY_DIR}/scenes/NAME/ by every build
# (part of ALL; rerun whenever rrrt changes), so the main job and the tests
# find them without a manual step.
set(RRRT_SCENES_DIR ${CMAKE_BINARY_DIR}/scenes)
set(rrrt_scene_files)
foreach(scene notch torus flange alpha)
  set(cfg ${RRRT_SCENES_DIR}/${scene}/${scene}.cfg)
  add_custom_command(OUTPUT ${cfg}
    COMMAND rrrt datasets generate ${scene} --out ${RRRT_SCENES_DIR}/${scene} --quiet
    DEPENDS rrrt
    COMMENT "Generating benchmark scene ${scene} in ${RRRT_SCENES_DIR}/${scene}"
    VERBATIM)
  list(APPEND rrrt_scene_files ${cfg})
endforeach()
add_custom_target(rrrt_scenes ALL DEPENDS ${rrrt_scene_files})

# The rrrt Python module: bindings over rrrt_frontend and the libraries.
if(RRRT_WITH_PYTHON)
  add_subdirectory(python)
endif()
