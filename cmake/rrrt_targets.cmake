# rrrt_target_defaults(TARGET): what every rrrt target compiles with: C++17
# without GNU extensions (a compile feature of the target, so the CMake
# package hands it on to users) and, for our own code, the warnings.
function(rrrt_target_defaults target)
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_compile_features(${target} INTERFACE cxx_std_17)
    return()
  endif()
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:rrrt_warnings>)
endfunction()

# rrrt_bridge_definition(VARIABLE SOURCE...): defines VARIABLE as 1 or 0 in
# these sources only, so that turning a bridge off recompiles only the files
# that ask about it (ccache keeps serving the rest).
function(rrrt_bridge_definition variable)
  if(${variable})
    set(value 1)
  else()
    set(value 0)
  endif()
  set_property(SOURCE ${ARGN} APPEND PROPERTY COMPILE_DEFINITIONS ${variable}=${value})
endfunction()
