# Fuzzing (issue 5). fuzz_inputs.cpp holds the entry points: one per parser, accepting InputError
# as the outcome for bad input. The normal test builds replay the seed corpus and the bug
# reproducers through them (test_fuzz_corpus); the `fuzz` preset (clang, SEICHE_BUILD_FUZZ) builds
# the libFuzzer targets instead, run for a bounded time by scripts/fuzz.sh.
#
# The case schema comes from seiche_casefile (config, sph and fem): no app sources.
add_library(seiche_fuzz_inputs STATIC fuzz_inputs.cpp)
target_include_directories(seiche_fuzz_inputs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(seiche_fuzz_inputs PUBLIC seiche_casefile seiche_seismic
                      PRIVATE seiche_warnings)

if(SEICHE_BUILD_FUZZ)
  foreach(target case_file gmsh ground_motion)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE seiche_fuzz_inputs seiche_warnings)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  endforeach()
else()
  seiche_add_test(test_fuzz_corpus SOURCES test_fuzz_corpus.cpp LIBS seiche_fuzz_inputs
                  LABELS fuzz)
endif()
