# rrrt::planning: SE(3) space, DISP nearest neighbours, local planners, RRT, RRRT.
file(GLOB RRRT_PLANNING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rrrt_planning ${RRRT_PLANNING_SOURCES})
add_library(rrrt::planning ALIAS rrrt_planning)
target_include_directories(rrrt_planning PUBLIC $<BUILD_INTERFACE:${RRRT_INCLUDE_ROOT}>)
target_link_libraries(rrrt_planning PUBLIC rrrt_geometry rrrt_datasets PRIVATE rrrt_warnings)
