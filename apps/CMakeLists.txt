# The rrrt program: one file per sub-command under rrrt/commands/, each
# registering itself, so adding a command touches no shared file.
file(GLOB RRRT_APP_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/rrrt/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/rrrt/commands/*.cpp)
add_executable(rrrt ${RRRT_APP_SOURCES})
target_include_directories(rrrt PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rrrt PRIVATE rrrt_ompl rrrt_planning rrrt_datasets rrrt_geometry rrrt_render rrrt_warnings)
target_compile_definitions(rrrt PRIVATE RRRT_OMPLAPP_DIR="${RRRT_OMPLAPP_DIR}")
target_compile_definitions(rrrt PRIVATE RRRT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
