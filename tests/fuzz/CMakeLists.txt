# libFuzzer targets for the file readers (configure with -DRRRT_FUZZ=ON and
# clang; see cmake/sanitizers.cmake and .ci/fuzz-smoke.sh). Not run by ctest:
# .ci/fuzz-smoke.sh runs each for a bounded time on its seed corpus
# (tests/fuzz/corpus/NAME plus the matching files of tests/bad_inputs).
function(rrrt_add_fuzzer name source)
  add_executable(rrrt_fuzz_${name} ${source})
  target_link_libraries(rrrt_fuzz_${name} PRIVATE ${ARGN} rrrt_warnings)
  target_include_directories(rrrt_fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(rrrt_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(rrrt_fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  list(APPEND RRRT_FUZZERS rrrt_fuzz_${name})
  set(RRRT_FUZZERS ${RRRT_FUZZERS} PARENT_SCOPE)
endfunction()

foreach(format off obj stl ply dae)
  rrrt_add_fuzzer(${format} mesh_fuzzer.cpp rrrt_geometry)
  target_compile_definitions(rrrt_fuzz_${format} PRIVATE RRRT_FUZZ_MESH_EXTENSION=".${format}")
endforeach()
rrrt_add_fuzzer(problem problem_fuzzer.cpp rrrt_datasets rrrt_geometry)
rrrt_add_fuzzer(path path_fuzzer.cpp rrrt_datasets rrrt_geometry)
add_custom_target(rrrt_fuzzers DEPENDS ${RRRT_FUZZERS})
