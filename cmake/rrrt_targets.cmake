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

# rrrt_module(NAME ENABLED OWNER OPENER SOURCE LIBRARIES...): the module
# rrrt_NAME, opened with dlopen (geometry/module_path.h) by the source file
# OPENER, built from SOURCE when ENABLED and with OWNER, installed in
# LIBDIR/rrrt and put where it will be installed relative to the programs in
# the build tree too; OPENER gets its file name and install folder
# (RRRT_<NAME>_FILE_NAME, _INSTALL_DIR) either way.
include(GNUInstallDirs)
function(rrrt_module name enabled owner opener source)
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
    # Whatever links OWNER can use it: the module is built with it (once
    # every directory is read, so OWNER may be defined after the module; a
    # deferred call reads variables when it runs, hence the EVAL).
    cmake_language(EVAL CODE
      "cmake_language(DEFER DIRECTORY \"${CMAKE_SOURCE_DIR}\" CALL add_dependencies ${owner} ${target})")
  else()
    set_property(SOURCE ${opener} APPEND PROPERTY COMPILE_DEFINITIONS
      RRRT_${upper}_FILE_NAME="${CMAKE_SHARED_MODULE_PREFIX}${target}${CMAKE_SHARED_MODULE_SUFFIX}")
  endif()
  set_property(SOURCE ${opener} APPEND PROPERTY COMPILE_DEFINITIONS
    RRRT_${upper}_INSTALL_DIR="${CMAKE_INSTALL_LIBDIR}/rrrt")
endfunction()
