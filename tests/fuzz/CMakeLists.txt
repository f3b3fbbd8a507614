# libFuzzer targets for the dictionary and case readers (TFSPH_FUZZ=ON, clang; see the preset
# "fuzz" and ./Alltest --fuzz). Each runs for TFSPH_FUZZ_SECONDS in the CTest label fuzz, from
# the committed corpus (read only) plus a working corpus in the build tree; a crash leaves its
# input under artifacts/.
set(TFSPH_FUZZ_SECONDS 30 CACHE STRING "seconds each fuzz target runs in the CTest label fuzz")
set(TFSPH_FUZZ_SECONDS_ENV $ENV{TFSPH_FUZZ_SECONDS})
if(TFSPH_FUZZ_SECONDS_ENV)
  set(TFSPH_FUZZ_SECONDS ${TFSPH_FUZZ_SECONDS_ENV})
endif()

foreach(target Dictionary Case)
  add_executable(fuzz${target} ${target}Fuzz.cpp)
  target_link_libraries(fuzz${target} PRIVATE tfsph)
  target_compile_options(fuzz${target} PRIVATE ${TFSPH_WARNINGS} -fsanitize=fuzzer)
  target_link_options(fuzz${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz${target} PRIVATE TFSPH_FUZZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus/${target})
  file(MAKE_DIRECTORY ${work} ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
  add_test(NAME fuzz.${target}
    COMMAND fuzz${target} -max_total_time=${TFSPH_FUZZ_SECONDS} -timeout=20 -rss_limit_mb=3000
            -print_final_stats=1
            -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/${target}-
            ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  set_tests_properties(fuzz.${target} PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
