# rrrt::render: offscreen figures. Only render/osmesa/*.cpp include OSMesa/GL,
# and they are built as the module rrrt_osmesa, which render() opens on the
# first drawing (render/osmesa/osmesa_module.h): a process that draws
# nothing does not pay for loading OSMesa and libLLVM. RRRT_WITH_OSMESA=OFF
# leaves the module out; render() then says so.
include(GNUInstallDirs)

# The GL-free pieces the module draws with, compiled once for both.
add_library(rrrt_render_drawing OBJECT
  camera.cpp
  color.cpp
  distinct_triangles.cpp
  downsample.cpp
  feature_edges.cpp
  image.cpp
  render_scene.cpp)
rrrt_target_defaults(rrrt_render_drawing)
target_include_directories(rrrt_render_drawing PUBLIC $<BUILD_INTERFACE:${RRRT_INCLUDE_ROOT}>)
target_link_libraries(rrrt_render_drawing PUBLIC Eigen3::Eigen rrrt_geometry PRIVATE PNG::PNG)

add_library(rrrt_render renderer.cpp module_path.cpp planning_figure.cpp tree_file.cpp video_encoder.cpp animation.cpp $<TARGET_OBJECTS:rrrt_render_drawing>)
add_library(rrrt::render ALIAS rrrt_render)
rrrt_target_defaults(rrrt_render)
target_include_directories(rrrt_render PUBLIC $<BUILD_INTERFACE:${RRRT_INCLUDE_ROOT}>)
target_link_libraries(rrrt_render PUBLIC Eigen3::Eigen rrrt_geometry PRIVATE PNG::PNG ${CMAKE_DL_LIBS})
rrrt_bridge_definition(RRRT_WITH_OSMESA renderer.cpp)

# rrrt_render_module(NAME ENABLED OPENER SOURCE LIBRARIES...): the module
# NAME (rrrt_NAME, opened with dlopen by the source file OPENER) built from
# SOURCE when ENABLED, installed in LIBDIR/rrrt and put where it will be
# installed relative to the programs in the build tree too; OPENER gets its
# file name and install folder (RRRT_<NAME>_FILE_NAME, _INSTALL_DIR) either way.
function(rrrt_render_module name enabled opener source)
  string(TOUPPER ${name} upper)
  set(target rrrt_${name})
  if(${enabled})
    add_library(${target} MODULE ${source})
    rrrt_target_defaults(${target})
    target_include_directories(${target} PRIVATE ${RRRT_INCLUDE_ROOT})
    target_link_libraries(${target} PRIVATE ${ARGN})
    # No undefined symbol may wait for dlopen to fail on it (but a
    # sanitizer's runtime, which clang links into executables only, is one).
    if(NOT RRRT_SANITIZE)
      target_link_options(${target} PRIVATE -Wl,--no-undefined)
    endif()
    install(TARGETS ${target} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/rrrt)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/rrrt)
    set_property(SOURCE ${opener} APPEND PROPERTY COMPILE_DEFINITIONS
      RRRT_${upper}_FILE_NAME="$<TARGET_FILE_NAME:${target}>")
    # Whatever links rrrt_render can use it: the module is built with it.
    add_dependencies(rrrt_render ${target})
  else()
    set_property(SOURCE ${opener} APPEND PROPERTY COMPILE_DEFINITIONS
      RRRT_${upper}_FILE_NAME="${CMAKE_SHARED_MODULE_PREFIX}${target}${CMAKE_SHARED_MODULE_SUFFIX}")
  endif()
  set_property(SOURCE ${opener} APPEND PROPERTY COMPILE_DEFINITIONS
    RRRT_${upper}_INSTALL_DIR="${CMAKE_INSTALL_LIBDIR}/rrrt")
endfunction()

# Linking the OBJECT library links its objects (and their PNG) into the module.
rrrt_render_module(osmesa RRRT_WITH_OSMESA renderer.cpp osmesa/osmesa_renderer.cpp
  rrrt_render_drawing PkgConfig::OSMESA)

# Videos: only render/ffmpeg/ includes FFmpeg's libraries, built as the
# module rrrt_ffmpeg (render/ffmpeg/ffmpeg_module.h), opened when the first
# video is written, as the OSMesa module is by the first drawing.
rrrt_render_module(ffmpeg RRRT_WITH_FFMPEG video_encoder.cpp ffmpeg/video_encoder.cpp
  Eigen3::Eigen PkgConfig::LIBAV)
rrrt_bridge_definition(RRRT_WITH_FFMPEG video_encoder.cpp)
