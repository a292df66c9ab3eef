# rrrt::datasets: problem files (OMPL.app format), procedural benchmark scenes.
file(GLOB RRRT_DATASETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rrrt_datasets ${RRRT_DATASETS_SOURCES})
add_library(rrrt::datasets ALIAS rrrt_datasets)
target_include_directories(rrrt_datasets PUBLIC $<BUILD_INTERFACE:${RRRT_INCLUDE_ROOT}>)
target_link_libraries(rrrt_datasets PUBLIC rrrt_geometry PRIVATE $<BUILD_INTERFACE:rrrt_warnings>)
