# Generated code of URDF arms (issue 13): the robots/urdf arms (committed in generated/), every
# chain of ../shared/urdf/chains.json and 40 random URDFs with mimic joints (both generated at
# build time by kinegen_generate and custom commands), all in one test executable
# (urdf_generated_test) against KDL chains built from urdfdom's reading and the runtime's chain
# reference; and ur5_arm through the generated robot test template.
#
# CI budget: the template test is one of the Release stage's generated robot tests; the sweep
# (53 generated headers) is in the Release
# stage only, as the generated-code sweeps of the random DH arms are.

# The template for one URDF arm: square, with base and tool flange folded in.
kinegen_generated_robot_test(ur5_arm URDF SQUARE 1 SPEC ${PROJECT_SOURCE_DIR}/robots/urdf/ur5_arm.urdf
                             BASE base_link TIP tool0 INCLUDE_DIR ${PROJECT_SOURCE_DIR}/generated)

if(KINEGEN_SANITIZE)
  return()
endif()

set(urdf_cases "")   # KG_CASE(...) lines of the cases header
set(urdf_includes "")
set(urdf_links "")
set(urdf_headers "")
macro(urdf_case ns file base tip group kdl_tol)
  string(APPEND urdf_includes "#include <kinegen/robots/${ns}.hpp>\n#include <kinegen/robots/${ns}_spec.hpp>\n")
  string(APPEND urdf_cases "    KG_CASE(${ns}, \"${file}\", \"${base}\", \"${tip}\", \"${group}\", ${kdl_tol}), \\\n")
endmacro()

# robots/urdf: the committed generated/ code.
file(STRINGS ${PROJECT_SOURCE_DIR}/robots/urdf/chains.txt team_chains REGEX "^[^#]")
foreach(line ${team_chains})
  string(REGEX MATCHALL "[^ \t]+" fields "${line}")
  list(GET fields 0 file)
  list(GET fields 1 base)
  list(GET fields 2 tip)
  get_filename_component(ns ${file} NAME_WE)
  urdf_case(${ns} ${PROJECT_SOURCE_DIR}/robots/urdf/${file} ${base} ${tip} robots 1e-12)
endforeach()

# ../shared/urdf: each chain read literally (--snap 0) where the analysis is quick that way, so
# that KDL's literal reading must agree to 1e-12. The 7-joint arms and the Jaco take minutes with
# every constant a (cos, sin) pair of its own: those are generated with the default snapping, and
# where their files write pi/2 to 12 digits (iiwa, Jaco) KDL's literal reading is 1e-9 away (the
# issue's bound for snapping); the runtime reference, read from the same header, still 1e-12.
set(n_chains 0)
if(EXISTS ${KINEGEN_SHARED_URDF_DIR}/chains.json)
  file(READ ${KINEGEN_SHARED_URDF_DIR}/chains.json chains_json)
  string(JSON n_chains LENGTH "${chains_json}" chains)
endif()
math(EXPR last "${n_chains} - 1")
foreach(k RANGE 0 ${last})
  if(n_chains EQUAL 0)
    break()
  endif()
  string(JSON file GET "${chains_json}" chains ${k} file)
  string(JSON base GET "${chains_json}" chains ${k} base)
  string(JSON tip GET "${chains_json}" chains ${k} tip)
  set(ns shared_chain_${k})
  set(snap SNAP 0)
  set(tol 1e-12)
  if(file MATCHES "^(panda|kuka_iiwa|kinova)")
    set(snap "")
    if(NOT file MATCHES "^panda")  # Panda writes pi/2 to 17 digits: its snaps move nothing
      set(tol 1e-9)
    endif()
  endif()
  kinegen_generate(${ns}_kin SPEC ${KINEGEN_SHARED_URDF_DIR}/${file} BASE ${base} TIP ${tip}
                   NAME ${ns} ${snap} OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/test_robots/urdf_chains)
  list(APPEND urdf_links ${ns}_kin)
  urdf_case(${ns} ${KINEGEN_SHARED_URDF_DIR}/${file} ${base} ${tip} shared ${tol})
endforeach()

# 40 random URDFs of tests/support/random_urdf.hpp: the first 40 seeds of 1..80 whose whole
# analysis (kinegen generate) takes under a second here. A third of them take over 4 s, seed 7
# minutes (several odd constants, each a (cos, sin) pair of its own in the det factorization); their
# symbolic models are checked against KDL in urdf_import_test, and the generated code does not
# depend on how long the analysis took.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/test_robots/urdf_random)
set(seeds 1 2 3 6 9 12 13 14 15 16 18 19 20 24 25 26 27 30 31 32 33 36 37 39 42 43 44 45 48 49 50
    52 55 59 60 62 63 66 67 68)
set(random_files "")
foreach(seed ${seeds})
  list(APPEND random_files ${dir}/random_urdf_${seed}.urdf ${dir}/random_urdf_${seed}.tip)
endforeach()
add_custom_command(OUTPUT ${random_files}
  COMMAND write_random_arms --urdf ${dir} ${seeds}
  DEPENDS write_random_arms
  COMMENT "writing 40 random URDFs" VERBATIM)
foreach(seed ${seeds})
  set(ns urdf_random_${seed})
  set(headers ${dir}/kinegen/robots/${ns}.hpp ${dir}/kinegen/robots/${ns}_spec.hpp)
  add_custom_command(OUTPUT ${headers}
    COMMAND ${CMAKE_COMMAND} -DKINEGEN=$<TARGET_FILE:kinegen> -DURDF=${dir}/random_urdf_${seed}.urdf
            -DNAME=${ns} -DOUT=${dir} -P ${CMAKE_CURRENT_SOURCE_DIR}/generate_random_urdf.cmake
    DEPENDS ${dir}/random_urdf_${seed}.urdf kinegen ${CMAKE_CURRENT_SOURCE_DIR}/generate_random_urdf.cmake
    COMMENT "kinegen: generating random URDF ${seed}" VERBATIM)
  list(APPEND urdf_headers ${headers})
  urdf_case(${ns} ${dir}/random_urdf_${seed}.urdf base "" random 1e-12)
endforeach()

set(cases_header ${CMAKE_CURRENT_BINARY_DIR}/urdf_generated_cases.hpp)
file(CONFIGURE OUTPUT ${cases_header} CONTENT
"// Written by tests/urdf_generated_tests.cmake: the generated URDF arms urdf_generated_test checks.
#pragma once

${urdf_includes}
#define KINEGEN_URDF_CASES \\
${urdf_cases}
" @ONLY)

add_executable(urdf_generated_test ${CMAKE_CURRENT_SOURCE_DIR}/urdf_generated_test.cpp ${urdf_headers})
target_include_directories(urdf_generated_test PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${dir}
                                                       ${PROJECT_SOURCE_DIR}/generated)
target_include_directories(urdf_generated_test SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(urdf_generated_test PRIVATE ${urdf_links} kinegen::runtime
                      kinegen_test_spec_table PkgConfig::URDFDOM ${orocos_kdl_LIBRARIES}
                      GTest::gtest_main)
target_compile_options(urdf_generated_test PRIVATE ${KINEGEN_WARNINGS})
target_compile_definitions(urdf_generated_test PRIVATE KINEGEN_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots"
                                                      KINEGEN_SHARED_CHAINS=${n_chains})
kinegen_add_gtests(urdf_generated_test)
