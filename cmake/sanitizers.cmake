# Sanitizer and fuzzing builds (.ci/sanitize.sh, .ci/fuzz-smoke.sh), each in
# its own build folder:
#   -DRRRT_SANITIZE=address,undefined   AddressSanitizer + UBSan (UB is fatal)
#   -DRRRT_SANITIZE=thread              ThreadSanitizer
#   -DRRRT_FUZZ=ON                      libFuzzer targets in tests/fuzz (clang;
#                                       every target gets coverage hooks)
#   -DRRRT_LIBRARY_TESTS_ONLY=ON        test executables without the build-order
#                                       dependency on the rrrt program and the
#                                       generated scenes (a fast sanitizer subset)
# The flags apply to every target defined after this file is included (all of
# rrrt's); the Debian libraries (CGAL is header-only, so it is instrumented;
# FCL, assimp, OMPL, GMP are not) stay as they are.
set(RRRT_SANITIZE "" CACHE STRING "Sanitizers for every rrrt target, e.g. address,undefined or thread (empty: none)")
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
  add_compile_options(-fsanitize=${RRRT_SANITIZE} -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${RRRT_SANITIZE})
  if("undefined" IN_LIST rrrt_sanitizers)
    # Undefined behaviour fails the test instead of printing and going on.
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()

if(RRRT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RRRT_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
