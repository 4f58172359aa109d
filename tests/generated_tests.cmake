# One test executable per generated robot: the committed generated/ code of robots/, and robots
# generated at build time only for the tests (tests/robots/, and random arms with angle
# parameters); and a check that generated/ is exactly what the generator makes from robots/ today.
find_program(KINEGEN_CLANGXX NAMES clang++ clang++-14)

# The reference DH table of a spec at parameters a test chooses (the parameter tests).
add_library(kinegen_test_spec_table STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/spec_table.cpp)
target_include_directories(kinegen_test_spec_table PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# kinegen_core PUBLIC: its interface source (the sanitizer defaults, under KINEGEN_SANITIZE) must be
# compiled into each test executable itself; from inside this static library the linker would
# never pull it in, and CLN's static allocations would fail every test under LeakSanitizer.
target_link_libraries(kinegen_test_spec_table PUBLIC kinegen::runtime kinegen_core)
target_compile_options(kinegen_test_spec_table PRIVATE ${KINEGEN_WARNINGS})
target_compile_definitions(kinegen_test_spec_table PRIVATE KINEGEN_ROBOTS_DIR="${KINEGEN_ROBOTS_DIR}")

# generated_<robot>_test from generated_robot_test.cpp.in, for the headers of ROBOT under
# INCLUDE_DIR made from SPEC; SQUARE says whether the task is square (det_jacobian exists).
# HEADERS, if given, are the build-time outputs the test waits for. URDF: an arm generated from
# the URDF file SPEC (chain BASE to TIP), checked against its chain reference and a KDL chain
# built from urdfdom's reading of the file.
# Under the sanitizers (the second stage of scripts/run-tests), one robot of each kind: prismatic,
# redundant, fewer task rows, closed-form IK, base and tool, angle parameters, singular
# everywhere. Each generated test costs about a minute to build there, and the Release stage
# runs every robot's.
set(KINEGEN_SANITIZED_ROBOTS puma560 ur5 stanford iiwa7 scara seed_rrrrrp base_tool angle_params
    random_angles_5)

function(kinegen_generated_robot_test ROBOT)
  cmake_parse_arguments(KG "URDF" "SQUARE;SPEC;INCLUDE_DIR;BASE;TIP" "HEADERS;LINK" ${ARGN})
  if(KINEGEN_SANITIZE AND NOT ROBOT IN_LIST KINEGEN_SANITIZED_ROBOTS)
    return()
  endif()
  set(KG_SPEC_FILE ${KG_SPEC})
  if(KG_URDF)
    set(KG_URDF 1)
    set(KG_REFERENCE chain)
  else()
    set(KG_URDF 0)
    set(KG_REFERENCE table)
  endif()
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/generated_robot_test.cpp.in
                 ${CMAKE_CURRENT_BINARY_DIR}/generated_${ROBOT}_test.cpp @ONLY)
  set(test generated_${ROBOT}_test)
  add_executable(${test} ${CMAKE_CURRENT_BINARY_DIR}/${test}.cpp ${KG_HEADERS})
  target_include_directories(${test} PRIVATE ${KG_INCLUDE_DIR})
  target_link_libraries(${test} PRIVATE kinegen::runtime kinegen_test_spec_table GTest::gtest_main
                                        ${orocos_kdl_LIBRARIES} ${KG_LINK})
  if(KG_URDF)
    target_link_libraries(${test} PRIVATE PkgConfig::URDFDOM)
  endif()
  target_include_directories(${test} SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_compile_options(${test} PRIVATE ${KINEGEN_WARNINGS} -Wpedantic)
  kinegen_use_test_pch(${test} PEDANTIC)
  kinegen_add_gtests(${test})
  # The same code, every scalar type, under clang++ with -Wpedantic -Werror as well; for the
  # robots of the sanitizer stage, that stage's clang++ build of this test is the same check.
  if(KINEGEN_CLANGXX AND NOT ROBOT IN_LIST KINEGEN_SANITIZED_ROBOTS)
    add_test(NAME generated_${ROBOT}_compiles_with_clang
      COMMAND ${KINEGEN_CLANGXX} -std=c++20 -fsyntax-only -Wall -Wextra -Wpedantic -Werror
              -I${KG_INCLUDE_DIR} -I${PROJECT_SOURCE_DIR}/runtime/include
              -I${CMAKE_CURRENT_SOURCE_DIR} -isystem /usr/include/eigen3
              ${CMAKE_CURRENT_BINARY_DIR}/${test}.cpp)
  endif()
endfunction()

file(GLOB kinegen_generated_headers ${PROJECT_SOURCE_DIR}/generated/kinegen/robots/*_spec.hpp)
list(SORT kinegen_generated_headers)
foreach(spec_header ${kinegen_generated_headers})
  get_filename_component(ROBOT ${spec_header} NAME_WE)
  string(REGEX REPLACE "_spec$" "" ROBOT ${ROBOT})
  # URDF arms (robots/urdf/): see urdf_generated_tests.cmake.
  file(STRINGS ${spec_header} chain_reference REGEX "ChainTable chain\\(\\)")
  if(chain_reference)
    continue()
  endif()
  file(STRINGS ${PROJECT_SOURCE_DIR}/generated/kinegen/robots/${ROBOT}.hpp has_det REGEX "num_singular_factors =")
  if(has_det)
    set(square 1)
  else()
    set(square 0)
  endif()
  kinegen_generated_robot_test(${ROBOT} SQUARE ${square} SPEC ${PROJECT_SOURCE_DIR}/robots/${ROBOT}.yaml
                               INCLUDE_DIR ${PROJECT_SOURCE_DIR}/generated)
endforeach()

# The arm of issue 19 (twist and joint offset as parameters): generated at build time with
# kinegen_generate(), run through the template and through its own regression test.
kinegen_generate(angle_params_kin SPEC ${CMAKE_CURRENT_SOURCE_DIR}/robots/angle_params.yaml
                 OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/test_robots/angle_params)
kinegen_generated_robot_test(angle_params SQUARE 1 SPEC ${CMAKE_CURRENT_SOURCE_DIR}/robots/angle_params.yaml
                             INCLUDE_DIR ${CMAKE_CURRENT_BINARY_DIR}/test_robots/angle_params
                             LINK angle_params_kin)
add_executable(angle_params_test ${CMAKE_CURRENT_SOURCE_DIR}/angle_params_test.cpp)
target_link_libraries(angle_params_test PRIVATE angle_params_kin GTest::gtest_main)
target_compile_options(angle_params_test PRIVATE ${KINEGEN_WARNINGS} -Wpedantic)
kinegen_add_gtests(angle_params_test)

# Seeded random arms whose twists and joint offsets are parameters (random_angle_param_arm_spec):
# spec written, then generated, at build time. The seeds cover standard and modified DH, 3 and 4
# joints, prismatic joints, a shared parameter with both signs, a squared sin(tw) factor (8) and
# an arm singular everywhere (5); each generates in a few seconds.
foreach(seed 1 2 3 5 7 8)
  set(ROBOT random_angles_${seed})
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/test_robots/${ROBOT})
  set(spec ${dir}/${ROBOT}.yaml)
  add_custom_command(OUTPUT ${spec}
    COMMAND write_random_arms --angle-params ${dir} ${seed}
    DEPENDS write_random_arms
    COMMENT "writing random arm ${ROBOT}" VERBATIM)
  set(headers ${dir}/kinegen/robots/${ROBOT}.hpp ${dir}/kinegen/robots/${ROBOT}_spec.hpp)
  add_custom_command(OUTPUT ${headers}
    COMMAND kinegen::kinegen generate ${spec} -o ${dir} --quiet
    DEPENDS ${spec} kinegen::kinegen
    COMMENT "kinegen: generating ${ROBOT}" VERBATIM)
  kinegen_generated_robot_test(${ROBOT} SQUARE 1 SPEC ${spec} INCLUDE_DIR ${dir} HEADERS ${headers})
endforeach()

add_test(NAME generated_files_are_fresh
  COMMAND ${CMAKE_COMMAND} -DKINEGEN=$<TARGET_FILE:kinegen> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/fresh_generated -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generated_fresh.cmake)

# An arm with base and tool frames (issue 12): the generated code against the reference and KDL,
# both applying the frames on their own.
kinegen_generate(base_tool_kin SPEC ${CMAKE_CURRENT_SOURCE_DIR}/robots/base_tool.yaml
                 OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/test_robots/base_tool)
kinegen_generated_robot_test(base_tool SQUARE 1 SPEC ${CMAKE_CURRENT_SOURCE_DIR}/robots/base_tool.yaml
                             INCLUDE_DIR ${CMAKE_CURRENT_BINARY_DIR}/test_robots/base_tool
                             LINK base_tool_kin)
