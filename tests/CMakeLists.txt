find_package(GTest REQUIRED)
# The tests read kinegen's JSON with a real parser.
find_package(nlohmann_json 3 REQUIRED)
include(GoogleTest)
# kinegen_add_gtests(target): its GoogleTest cases as ctests, one each; or, with
# KINEGEN_CTEST_PER_BINARY (the sanitizer stage of scripts/run-tests), the binary as one ctest,
# since a sanitized process takes about 0.3 s to start and there are some 800 cases.
function(kinegen_add_gtests target)
  if(KINEGEN_CTEST_PER_BINARY)
    add_test(NAME ${target} COMMAND ${target})
  else()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()
find_package(orocos_kdl REQUIRED)

# The headers nearly every test includes (GoogleTest, Eigen, KDL; GiNaC for the tests that link
# the generator's core), compiled once per build and reused by each test: parsing them took about
# 10 s in each of the ~70 test files, the largest part of CI's build time. Two sets, because
# GiNaC's header has static initialisers that need the library linked.
# kinegen_use_test_pch(target [CORE | PEDANTIC]) opts a test in. GCC 12 reports a -Wstringop-overflow false
# positive in std::char_traits (GCC bug 105651, and -Warray-bounds the same) once these headers
# come first; tests only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(KINEGEN_TEST_PCH_WARNINGS -Wno-stringop-overflow -Wno-array-bounds)
endif()
set(KINEGEN_TEST_PCH_HEADERS <gtest/gtest.h> <Eigen/Dense> <kdl/chain.hpp>
    <kdl/chainfksolverpos_recursive.hpp> <kdl/chainjnttojacsolver.hpp>)
# A third set for the generated-code tests, which build with -Wpedantic: that flag changes the
# predefined macros (__cpp_runtime_arrays), and a header precompiled without it is refused.
foreach(kind runtime core pedantic)
  set(pch kinegen_test_pch_${kind})
  add_library(${pch} STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/pch_anchor.cpp)
  target_link_libraries(${pch} PRIVATE kinegen::runtime GTest::gtest)
  target_include_directories(${pch} SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_compile_options(${pch} PRIVATE ${KINEGEN_WARNINGS} ${KINEGEN_TEST_PCH_WARNINGS})
  set(headers ${KINEGEN_TEST_PCH_HEADERS})
  if(NOT kind STREQUAL "runtime")
    target_link_libraries(${pch} PRIVATE kinegen_core)
    list(APPEND headers <ginac/ginac.h>)
  endif()
  if(kind STREQUAL "pedantic")
    target_compile_options(${pch} PRIVATE -Wpedantic)
  endif()
  target_precompile_headers(${pch} PRIVATE ${headers})
endforeach()
function(kinegen_use_test_pch target)
  set(kind runtime)
  if("CORE" IN_LIST ARGN)
    set(kind core)
  elseif("PEDANTIC" IN_LIST ARGN)
    set(kind pedantic)
  endif()
  target_precompile_headers(${target} REUSE_FROM kinegen_test_pch_${kind})
  target_compile_options(${target} PRIVATE ${KINEGEN_TEST_PCH_WARNINGS})
endfunction()

include(${CMAKE_CURRENT_SOURCE_DIR}/runtime_tests.cmake)

set(KINEGEN_ROBOTS_DIR ${PROJECT_SOURCE_DIR}/robots)

function(kinegen_test name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE kinegen_core kinegen::runtime GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${KINEGEN_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    KINEGEN_ROBOTS_DIR="${KINEGEN_ROBOTS_DIR}"
    KINEGEN_EXE="$<TARGET_FILE:kinegen>"
    KINEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  kinegen_use_test_pch(${name} CORE)
  if(KINEGEN_SANITIZE)
    target_compile_definitions(${name} PRIVATE KINEGEN_SANITIZED=1)
  endif()
  kinegen_add_gtests(${name})
endfunction()

kinegen_test(spec_parser_test spec_parser_test.cpp)
kinegen_test(symbolic_core_test symbolic_core_test.cpp)
kinegen_test(known_determinants_test known_determinants_test.cpp)
kinegen_test(cli_determinism_test cli_determinism_test.cpp)
kinegen_test(rank_analysis_test rank_analysis_test.cpp)
kinegen_test(numeric_jacobian_test numeric_jacobian_test.cpp)
kinegen_test(velocity_test velocity_test.cpp)
kinegen_test(base_tool_test base_tool_test.cpp)
kinegen_test(trig_equation_test trig_equation_test.cpp)
kinegen_test(stable_layout_test stable_layout_test.cpp)
kinegen_test(generated_api_test generated_api_test.cpp)
kinegen_test(text_report_test text_report_test.cpp)
kinegen_test(ik_family_test ik_family_test.cpp)
target_link_libraries(ik_family_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(ik_family_test kinegen)
add_dependencies(cli_determinism_test kinegen)
kinegen_test(plot_svg_test plot_svg_test.cpp)
kinegen_test(plot_rank_drop_test plot_rank_drop_test.cpp)
target_link_libraries(plot_svg_test PRIVATE tinyxml2 ZLIB::ZLIB)
kinegen_test(plot_render_test plot_render_test.cpp)
kinegen_test(plot_cli_test plot_cli_test.cpp)
add_dependencies(plot_cli_test kinegen)

# Random arms of tests/support/random_arm.hpp as spec files: for the contract checker below and
# for the generated-code tests of arms with angle parameters (generated_tests.cmake).
add_executable(write_random_arms write_random_arms.cpp)
target_include_directories(write_random_arms PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(write_random_arms PRIVATE ${KINEGEN_WARNINGS})

include(${CMAKE_CURRENT_SOURCE_DIR}/generated_tests.cmake OPTIONAL)

# The team's external contract checker (JSON keys, factored det vs numeric det, generated header),
# where the shared folder sits beside the checkout as it does on the team's machines and in CI.
set(KINEGEN_CONTRACT_CHECK ${PROJECT_SOURCE_DIR}/../shared/contract-check/check.py)
if(EXISTS ${KINEGEN_CONTRACT_CHECK})
  file(GLOB KINEGEN_ROBOT_SPECS RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/robots/*.yaml)
  list(SORT KINEGEN_ROBOT_SPECS)
  add_test(NAME contract_check
    COMMAND /usr/bin/python3 ${KINEGEN_CONTRACT_CHECK} --kinegen $<TARGET_FILE:kinegen> ${KINEGEN_ROBOT_SPECS}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # The random arms among seeds 1-30 with a square J of full rank: the checker's factored det and
  # generated det_jacobian are checked on them. (Arms singular everywhere run the rank-drop
  # search, whose time in GiNaC's factor varies with the memory layout; robots/ covers it.)
  add_test(NAME contract_check_random_arms
    COMMAND ${CMAKE_COMMAND} -DWRITER=$<TARGET_FILE:write_random_arms> -DKINEGEN=$<TARGET_FILE:kinegen>
            -DCHECK=${KINEGEN_CONTRACT_CHECK} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/random_arms
            -DSEEDS=1,2,3,7,12,16,20,23,25,26,29
            -P ${CMAKE_CURRENT_SOURCE_DIR}/contract_check_random_arms.cmake
    # The checker compiles headers with -Iruntime/include (inverse() includes the runtime).
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()

# The sanitizer build proves its sanitizers are live: each canary must be reported.
if(KINEGEN_SANITIZE)
  add_executable(sanitizer_canary sanitizer_canary.cpp)
  target_compile_options(sanitizer_canary PRIVATE ${KINEGEN_WARNINGS})
  set(canaries "heap-overflow|AddressSanitizer: heap-buffer-overflow"
               "signed-overflow|runtime error: signed integer overflow"
               "leak|LeakSanitizer: detected memory leaks")
  foreach(c ${canaries})
    string(REPLACE "|" ";" c "${c}")
    list(GET c 0 mode)
    list(GET c 1 report)
    add_test(NAME sanitizer_reports_${mode} COMMAND sanitizer_canary ${mode})
    set_tests_properties(sanitizer_reports_${mode} PROPERTIES PASS_REGULAR_EXPRESSION "${report}")
  endforeach()
endif()

# Every hand-written source as clang-format writes it (scripts/install-deps installs clang-format).
find_program(KINEGEN_CLANG_FORMAT NAMES clang-format clang-format-14)
if(KINEGEN_CLANG_FORMAT)
  add_test(NAME format_check
    COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${KINEGEN_CLANG_FORMAT} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/format_check.cmake)
else()
  message(STATUS "kinegen: no clang-format, so no format_check test")
endif()

# Layers of generator/ point one way (util < model < spec, symbolic < analysis < report, codegen
# < plot < cli): no file includes a header of its own level's siblings or above. The second test
# runs the checker on a tree with one upward include, so that a checker that passes everything
# fails it.
add_test(NAME layering_check
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR}/generator)
add_test(NAME layering_check_rejects_upward_include
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py
          ${CMAKE_CURRENT_SOURCE_DIR}/layers_fixture)
set_tests_properties(layering_check_rejects_upward_include PROPERTIES WILL_FAIL TRUE)

# An installed kinegen used from another project (find_package + kinegen_generate).
add_test(NAME consumer_project
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer_project -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_project_test.cmake)

set(KINEGEN_SHARED_URDF_DIR ${PROJECT_SOURCE_DIR}/../shared/urdf CACHE PATH
    "the real URDF files the URDF tests read")
include(${CMAKE_CURRENT_SOURCE_DIR}/ik_tests.cmake)

# Bad input and faults (issue 7): the bad-spec catalogue and the analysis limits through the real
# binary, output faults (unwritable target, killed generator), and the spec and URDF fuzzers
# (label fuzz; the URDF one is seeded with the real URDFs of ../shared/urdf too).
kinegen_test(bad_specs_test bad_specs_test.cpp)
add_dependencies(bad_specs_test kinegen)
kinegen_test(output_faults_test output_faults_test.cpp)
add_dependencies(output_faults_test kinegen)
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_tests.cmake)

# Exactness on unusual arms (issue 18): checked against a quad-precision DH reference.
kinegen_test(exact_angles_test exact_angles_test.cpp)
target_link_libraries(exact_angles_test PRIVATE quadmath)
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # libquadmath's header lives in GCC's own include directory, which clang does not search.
  find_path(KINEGEN_QUADMATH_INCLUDE quadmath.h PATHS /usr/lib/gcc/x86_64-linux-gnu/*/include
            REQUIRED)
  target_include_directories(exact_angles_test SYSTEM PRIVATE ${KINEGEN_QUADMATH_INCLUDE})
endif()

# Singular samples and sets against the joint limits (issue 19 item 3).
kinegen_test(joint_limits_test joint_limits_test.cpp)
target_link_libraries(joint_limits_test PRIVATE nlohmann_json::nlohmann_json)

# URDF input (issue 13): the real URDFs of ../shared/urdf (read there, never copied) and random
# URDFs against KDL chains built from urdfdom's reading (a test-only dependency).
# Where the shared folder sits beside the checkout (the team's machines and CI), as for the
# contract checker above.
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
if(EXISTS ${KINEGEN_SHARED_URDF_DIR}/chains.json)
  kinegen_test(urdf_import_test urdf_import_test.cpp)
  target_include_directories(urdf_import_test SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(urdf_import_test PRIVATE PkgConfig::URDFDOM ${orocos_kdl_LIBRARIES}
                        nlohmann_json::nlohmann_json)
  target_compile_definitions(urdf_import_test PRIVATE
    KINEGEN_SHARED_URDF_DIR="${KINEGEN_SHARED_URDF_DIR}")
  # kinegen convert: URDF -> DH spec -> the runtime's DH reference, against the URDF model and KDL.
  kinegen_test(urdf_convert_test urdf_convert_test.cpp)
  target_include_directories(urdf_convert_test SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(urdf_convert_test PRIVATE PkgConfig::URDFDOM ${orocos_kdl_LIBRARIES}
                        nlohmann_json::nlohmann_json kinegen_test_spec_table)
  target_compile_definitions(urdf_convert_test PRIVATE
    KINEGEN_SHARED_URDF_DIR="${KINEGEN_SHARED_URDF_DIR}")
  add_dependencies(urdf_convert_test kinegen)
else()
  message(STATUS "kinegen: no ${KINEGEN_SHARED_URDF_DIR}/chains.json, so no urdf_import_test and no urdf_convert_test")
endif()
kinegen_test(urdf_cli_test urdf_cli_test.cpp)
target_link_libraries(urdf_cli_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(urdf_cli_test kinegen)
# The generated code of URDF arms (kinegen generate, kinegen_generate with BASE/TIP/SNAP).
include(${CMAKE_CURRENT_SOURCE_DIR}/urdf_generated_tests.cmake)

# With one ctest per binary, the longest ones first (ctest starts the highest COST first, and a
# fresh clone has no timings yet), so that none of them is left running alone at the end.
if(KINEGEN_CTEST_PER_BINARY)
  foreach(t exact_angles_test text_report_test urdf_import_test base_tool_test plot_cli_test
            contract_check_random_arms contract_check)
    if(TEST ${t})
      set_tests_properties(${t} PROPERTIES COST 100)
    endif()
  endforeach()
endif()
