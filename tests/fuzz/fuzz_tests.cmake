# The spec and URDF fuzzers as ctests (included from tests/CMakeLists.txt): fuzz_spec_build
# builds the separate clang project in tests/fuzz (libFuzzer, ASan, UBSan: spec_fuzzer and
# # urdf_fuzzer), and fuzz_spec_run and fuzz_urdf_run run them for KINEGEN_FUZZ_SECONDS each. All
# carry the label "fuzz" (ctest -L fuzz / -LE fuzz). Skipped where there is no clang++.
option(KINEGEN_FUZZ "Build and run the spec and URDF fuzzers (need clang++) as part of ctest" ON)
set(KINEGEN_FUZZ_SECONDS 60 CACHE STRING "Seconds of fuzzing in each fuzz_*_run test")
find_program(KINEGEN_CLANGXX NAMES clang++ clang++-14)
if(KINEGEN_FUZZ AND KINEGEN_CLANGXX)
  set(fuzz_bin ${CMAKE_CURRENT_BINARY_DIR}/fuzz)
  add_test(NAME fuzz_spec_build
    COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/fuzz ${fuzz_bin}/build
            --build-generator ${CMAKE_GENERATOR} --build-noclean
            --build-options -DCMAKE_CXX_COMPILER=${KINEGEN_CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo)
  set_tests_properties(fuzz_spec_build PROPERTIES FIXTURES_SETUP kinegen_fuzz LABELS fuzz TIMEOUT 1200)
  # Both fuzzers come from the one build; each runs for KINEGEN_FUZZ_SECONDS, side by side.
  foreach(kind spec urdf)
    add_test(NAME fuzz_${kind}_run
      COMMAND ${CMAKE_COMMAND} -DFUZZER=${fuzz_bin}/build/${kind}_fuzzer -DKIND=${kind}
              -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DSHARED_URDF_DIR=${KINEGEN_SHARED_URDF_DIR}
              -DWORK=${fuzz_bin}/run-${kind} -DSECONDS=${KINEGEN_FUZZ_SECONDS}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.cmake)
    set_tests_properties(fuzz_${kind}_run PROPERTIES FIXTURES_REQUIRED kinegen_fuzz LABELS fuzz
                         TIMEOUT 600 RUN_SERIAL FALSE)
  endforeach()
elseif(KINEGEN_FUZZ)
  message(STATUS "kinegen: no clang++, so no spec fuzzer tests")
endif()
