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

if(RRRT_WITH_OSMESA)
  # Linking the OBJECT library links its objects (and their PNG) into the module.
  add_library(rrrt_osmesa MODULE osmesa/osmesa_renderer.cpp)
  rrrt_target_defaults(rrrt_osmesa)
  target_link_libraries(rrrt_osmesa PRIVATE rrrt_render_drawing PkgConfig::OSMESA)
  # No undefined symbol may wait for dlopen to fail on it (but a sanitizer's
  # runtime, which clang links into executables only, is one).
  if(NOT RRRT_SANITIZE)
    target_link_options(rrrt_osmesa PRIVATE -Wl,--no-undefined)
  endif()
  install(TARGETS rrrt_osmesa LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/rrrt)
  # In the build tree where it is once installed, relative to the programs.
  set_target_properties(rrrt_osmesa PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/rrrt)
  set_property(SOURCE renderer.cpp APPEND PROPERTY COMPILE_DEFINITIONS
    RRRT_OSMESA_FILE_NAME="$<TARGET_FILE_NAME:rrrt_osmesa>")
  # Whatever links rrrt_render can draw: the module is built with it.
  add_dependencies(rrrt_render rrrt_osmesa)
else()
  set_property(SOURCE renderer.cpp APPEND PROPERTY COMPILE_DEFINITIONS
    RRRT_OSMESA_FILE_NAME="${CMAKE_SHARED_MODULE_PREFIX}rrrt_osmesa${CMAKE_SHARED_MODULE_SUFFIX}")
endif()
set_property(SOURCE renderer.cpp APPEND PROPERTY COMPILE_DEFINITIONS RRRT_OSMESA_INSTALL_DIR="${CMAKE_INSTALL_LIBDIR}/rrrt")

# Videos: only render/ffmpeg/ includes FFmpeg's libraries, built as the
# module rrrt_ffmpeg (render/ffmpeg/ffmpeg_module.h), opened when the first
# video is written, as the OSMesa module is.
if(RRRT_WITH_FFMPEG)
  add_library(rrrt_ffmpeg MODULE ffmpeg/video_encoder.cpp)
  rrrt_target_defaults(rrrt_ffmpeg)
  target_include_directories(rrrt_ffmpeg PRIVATE ${RRRT_INCLUDE_ROOT})
  target_link_libraries(rrrt_ffmpeg PRIVATE Eigen3::Eigen PkgConfig::LIBAV)
  if(NOT RRRT_SANITIZE)
    target_link_options(rrrt_ffmpeg PRIVATE -Wl,--no-undefined)
  endif()
  install(TARGETS rrrt_ffmpeg LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/rrrt)
  set_target_properties(rrrt_ffmpeg PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/rrrt)
  set_property(SOURCE video_encoder.cpp APPEND PROPERTY COMPILE_DEFINITIONS
    RRRT_FFMPEG_FILE_NAME="$<TARGET_FILE_NAME:rrrt_ffmpeg>")
  add_dependencies(rrrt_render rrrt_ffmpeg)
else()
  set_property(SOURCE video_encoder.cpp APPEND PROPERTY COMPILE_DEFINITIONS
    RRRT_FFMPEG_FILE_NAME="${CMAKE_SHARED_MODULE_PREFIX}rrrt_ffmpeg${CMAKE_SHARED_MODULE_SUFFIX}")
endif()
set_property(SOURCE video_encoder.cpp APPEND PROPERTY COMPILE_DEFINITIONS RRRT_FFMPEG_INSTALL_DIR="${CMAKE_INSTALL_LIBDIR}/rrrt")
rrrt_bridge_definition(RRRT_WITH_FFMPEG video_encoder.cpp)
