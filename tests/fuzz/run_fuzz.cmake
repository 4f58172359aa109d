# Runs a fuzzer for a bounded time (ctest fuzz_spec_run, fuzz_urdf_run) and fails if it finds a
# crash, a leak, a timeout or an out-of-memory input. KIND spec: seeded from robots/*.yaml and
# tests/bad_specs/; KIND urdf: from robots/*.urdf, tests/fuzz/urdf_seeds/ and SHARED_URDF_DIR
# (../shared/urdf, where it exists).
#   cmake -DFUZZER=... -DKIND=spec -DSOURCE_DIR=... -DWORK=... -DSECONDS=60 -P run_fuzz.cmake
foreach(v FUZZER KIND SOURCE_DIR WORK SECONDS)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_fuzz.cmake: -D${v}=... is required")
  endif()
endforeach()
set(corpus ${WORK}/corpus)
set(artifacts ${WORK}/artifacts)
file(REMOVE_RECURSE ${artifacts})
file(MAKE_DIRECTORY ${corpus} ${artifacts})
# Seeds: the shipped robots, the bad-input catalogue and the crash regressions. The corpus the
# fuzzer grows in ${corpus} is kept between runs (it lives in the build directory).
if(KIND STREQUAL "spec")
  file(GLOB seeds ${SOURCE_DIR}/robots/*.yaml ${SOURCE_DIR}/tests/bad_specs/*.yaml
       ${SOURCE_DIR}/tests/fuzz/regressions/*)
  set(max_len 4096)
else()
  file(GLOB seeds ${SOURCE_DIR}/robots/*.urdf ${SOURCE_DIR}/tests/fuzz/urdf_seeds/*)
  if(SHARED_URDF_DIR)
    file(GLOB shared ${SHARED_URDF_DIR}/*.urdf)
    list(APPEND seeds ${shared})
  endif()
  set(max_len 16384)
endif()
foreach(s ${seeds})
  if(NOT IS_DIRECTORY ${s})
    get_filename_component(n ${s} NAME)
    configure_file(${s} ${corpus}/seed-${n} COPYONLY)
  endif()
endforeach()
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env LSAN_OPTIONS=suppressions=${SOURCE_DIR}/tests/fuzz/lsan.supp
          UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
          ${FUZZER} -max_total_time=${SECONDS} -dict=${SOURCE_DIR}/tests/fuzz/${KIND}.dict -max_len=${max_len}
          -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=${artifacts}/ ${corpus}
  RESULT_VARIABLE rc
  OUTPUT_VARIABLE out ERROR_VARIABLE out)
string(REGEX MATCH "stat::number_of_executed_units: *[0-9]+" execs "${out}")
string(REGEX MATCHALL "cov: [0-9]+ ft: [0-9]+" cov "${out}")
list(LENGTH cov n)
if(n GREATER 0)
  math(EXPR last "${n} - 1")
  list(GET cov ${last} cov)
endif()
message(STATUS "${KIND} fuzzer: ${SECONDS} s, ${execs}, ${cov}")
file(GLOB found ${artifacts}/*)
if(NOT rc EQUAL 0 OR found)
  message("${out}")
  message(FATAL_ERROR "the ${KIND} fuzzer found a problem (exit ${rc}); reproduce with\n"
                      "  ${FUZZER} <artifact>\nartifacts: ${found}\n"
                      "Fix it, and add the input to the bad-input tests (with its expected message) "
                      "or to tests/fuzz/regressions/ (urdf_seeds/ for URDF).")
endif()
