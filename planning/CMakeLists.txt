# rrrt::planning: SE(3) space, DISP nearest neighbours, local planners, RRT, RRRT.
file(GLOB RRRT_PLANNING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rrrt_planning ${RRRT_PLANNING_SOURCES})
add_library(rrrt::planning ALIAS rrrt_planning)
target_include_directories(rrrt_planning PUBLIC $<BUILD_INTERFACE:${RRRT_INCLUDE_ROOT}>)
target_link_libraries(rrrt_planning PUBLIC rrrt_geometry rrrt_datasets PRIVATE $<BUILD_INTERFACE:rrrt_warnings>)

# rrrt::ompl: the OMPL bridge (the only code that includes OMPL). Its headers
# include OMPL, so it links OMPL publicly (in the build; the installed package
# takes OMPL's paths from OMPL's own config, see cmake/rrrtConfig.cmake.in).
file(GLOB RRRT_OMPL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ompl/*.cpp)
add_library(rrrt_ompl ${RRRT_OMPL_SOURCES})
add_library(rrrt::ompl ALIAS rrrt_ompl)
target_include_directories(rrrt_ompl SYSTEM PUBLIC "$<BUILD_INTERFACE:${OMPL_INCLUDE_DIRS}>")
target_link_libraries(rrrt_ompl PUBLIC rrrt_planning "$<BUILD_INTERFACE:${OMPL_LIBRARIES}>" PRIVATE $<BUILD_INTERFACE:rrrt_warnings>)
