# The spec fuzzer as ctests (included from tests/CMakeLists.txt): fuzz_spec_build builds the
# separate clang project in tests/fuzz (libFuzzer, ASan, UBSan) and fuzz_spec_run runs it for
# KINEGEN_FUZZ_SECONDS. Both carry the label "fuzz" (ctest -L fuzz / -LE fuzz). Skipped where
# there is no clang++.
option(KINEGEN_FUZZ "Build and run the spec fuzzer (needs clang++) as part of ctest" ON)
set(KINEGEN_FUZZ_SECONDS 60 CACHE STRING "Seconds of fuzzing in the fuzz_spec_run test")
find_program(KINEGEN_CLANGXX NAMES clang++ clang++-14)
if(KINEGEN_FUZZ AND KINEGEN_CLANGXX)
  set(fuzz_bin ${CMAKE_CURRENT_BINARY_DIR}/fuzz)
  add_test(NAME fuzz_spec_build
    COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/fuzz ${fuzz_bin}/build
            --build-generator ${CMAKE_GENERATOR} --build-noclean
            --build-options -DCMAKE_CXX_COMPILER=${KINEGEN_CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo)
  set_tests_properties(fuzz_spec_build PROPERTIES FIXTURES_SETUP kinegen_fuzz LABELS fuzz TIMEOUT 1200)
  add_test(NAME fuzz_spec_run
    COMMAND ${CMAKE_COMMAND} -DFUZZER=${fuzz_bin}/build/spec_fuzzer -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK=${fuzz_bin}/run -DSECONDS=${KINEGEN_FUZZ_SECONDS}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.cmake)
  set_tests_properties(fuzz_spec_run PROPERTIES FIXTURES_REQUIRED kinegen_fuzz LABELS fuzz
                       TIMEOUT 600 RUN_SERIAL FALSE)
elseif(KINEGEN_FUZZ)
  message(STATUS "kinegen: no clang++, so no spec fuzzer tests")
endif()
