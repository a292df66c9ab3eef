# rrrt::render: offscreen figures. Only render/osmesa/*.cpp include OSMesa/GL.
file(GLOB RRRT_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/osmesa/*.cpp)
add_library(rrrt_render ${RRRT_RENDER_SOURCES})
add_library(rrrt::render ALIAS rrrt_render)
target_include_directories(rrrt_render PUBLIC $<BUILD_INTERFACE:${RRRT_INCLUDE_ROOT}>)
target_link_libraries(rrrt_render PUBLIC Eigen3::Eigen rrrt_geometry PRIVATE $<BUILD_INTERFACE:rrrt_warnings> PkgConfig::OSMESA PNG::PNG)
