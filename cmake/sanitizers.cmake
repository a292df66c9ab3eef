# Sanitizer and fuzzing builds (.ci/sanitize.sh, .ci/fuzz-smoke.sh), each in
# its own build folder:
#   -DRRRT_SANITIZE=address,undefined   AddressSanitizer + UBSan (UB is fatal)
#   -DRRRT_SANITIZE=thread              ThreadSanitizer
#   -DRRRT_FUZZ=ON                      libFuzzer targets in tests/fuzz (clang;
#                                       every target gets coverage hooks)
#   -DRRRT_SANITIZE_TARGETS="a;b"       instrument only these targets (default:
#                                       every target); the rest compile exactly as
#                                       in the Release build, so ccache serves them
#   -DRRRT_LIBRARY_TESTS_ONLY=ON        test executables without the build-order
#                                       dependency on the rrrt program and the
#                                       generated scenes (a fast sanitizer subset)
# The flags apply to every target defined after this file is included (all of
# rrrt's); the Debian libraries (CGAL is header-only, so it is instrumented;
# FCL, assimp, OMPL, GMP are not) stay as they are.
set(RRRT_SANITIZE "" CACHE STRING "Sanitizers for every rrrt target, e.g. address,undefined or thread (empty: none)")
set(RRRT_SANITIZE_TARGETS "" CACHE STRING "Targets to instrument with RRRT_SANITIZE (empty: every target)")
option(RRRT_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
option(RRRT_LIBRARY_TESTS_ONLY "Test executables do not depend on the rrrt program and scenes" OFF)

if(RRRT_SANITIZE)
  string(REPLACE "," ";" rrrt_sanitizers "${RRRT_SANITIZE}")
  foreach(s IN LISTS rrrt_sanitizers)
    if(NOT s MATCHES "^(address|undefined|thread|leak)$")
      message(FATAL_ERROR "RRRT_SANITIZE: unknown sanitizer '${s}' (expected address, undefined, thread or leak)")
    endif()
  endforeach()
  if("thread" IN_LIST rrrt_sanitizers AND "address" IN_LIST rrrt_sanitizers)
    message(FATAL_ERROR "RRRT_SANITIZE: thread and address cannot be combined (use two build folders)")
  endif()
  set(rrrt_sanitize_flags -fsanitize=${RRRT_SANITIZE} -fno-omit-frame-pointer -g)
  if("undefined" IN_LIST rrrt_sanitizers)
    # Undefined behaviour fails the test instead of printing and going on.
    list(APPEND rrrt_sanitize_flags -fno-sanitize-recover=undefined)
  endif()
  # Every executable links the runtime (uninstrumented objects work with it).
  add_link_options(-fsanitize=${RRRT_SANITIZE})
  if(NOT RRRT_SANITIZE_TARGETS)
    add_compile_options(${rrrt_sanitize_flags})
  endif()
endif()

# Called at the end of the top-level CMakeLists.txt, once every target exists.
function(rrrt_apply_sanitizer_targets)
  if(NOT RRRT_SANITIZE OR NOT RRRT_SANITIZE_TARGETS)
    return()
  endif()
  foreach(t IN LISTS RRRT_SANITIZE_TARGETS)
    if(NOT TARGET ${t})
      message(FATAL_ERROR "RRRT_SANITIZE_TARGETS: no target '${t}'")
    endif()
    target_compile_options(${t} PRIVATE ${rrrt_sanitize_flags})
  endforeach()
endfunction()

if(RRRT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RRRT_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
