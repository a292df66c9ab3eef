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

add_library(rrrt_render renderer.cpp planning_figure.cpp tree_file.cpp video_encoder.cpp animation.cpp $<TARGET_OBJECTS:rrrt_render_drawing>)
add_library(rrrt::render ALIAS rrrt_render)
rrrt_target_defaults(rrrt_render)
target_include_directories(rrrt_render PUBLIC $<BUILD_INTERFACE:${RRRT_INCLUDE_ROOT}>)
target_link_libraries(rrrt_render PUBLIC Eigen3::Eigen rrrt_geometry PRIVATE PNG::PNG ${CMAKE_DL_LIBS})
rrrt_bridge_definition(RRRT_WITH_OSMESA renderer.cpp)


# Linking the OBJECT library links its objects (and their PNG) into the module.
rrrt_module(osmesa RRRT_WITH_OSMESA rrrt_render renderer.cpp osmesa/osmesa_renderer.cpp
  rrrt_render_drawing PkgConfig::OSMESA)

# Videos: only render/ffmpeg/ includes FFmpeg's libraries, built as the
# module rrrt_ffmpeg (render/ffmpeg/ffmpeg_module.h), opened when the first
# video is written, as the OSMesa module is by the first drawing.
rrrt_module(ffmpeg RRRT_WITH_FFMPEG rrrt_render video_encoder.cpp ffmpeg/video_encoder.cpp
  Eigen3::Eigen PkgConfig::LIBAV)
rrrt_bridge_definition(RRRT_WITH_FFMPEG video_encoder.cpp)
