# Runtime IK, singularity monitor and resolved-rate tests; include()d at the end of
# tests/CMakeLists.txt. They build on the committed generated headers and the runtime only.
find_package(GTest REQUIRED)
include(GoogleTest)

function(kinegen_ik_test name)
  add_executable(${name} ${CMAKE_CURRENT_LIST_DIR}/${name}.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/generated
                                             ${CMAKE_CURRENT_LIST_DIR})
  target_link_libraries(${name} PRIVATE kinegen::runtime GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${KINEGEN_WARNINGS})
  kinegen_use_test_pch(${name})
  kinegen_add_gtests(${name})
endfunction()

kinegen_ik_test(ik_solver_test)
kinegen_ik_test(ik_singularity_monitor_test)
kinegen_ik_test(ik_resolved_rate_test)

# The generated headers' factor names against the analyzer's output.
kinegen_ik_test(ik_factor_names_test)
target_link_libraries(ik_factor_names_test PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(ik_factor_names_test PRIVATE
  KINEGEN_EXE="$<TARGET_FILE:kinegen>" KINEGEN_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots")
add_dependencies(ik_factor_names_test kinegen)

# Closed-form inverse(): the robots/ arms that get one, and two test arms generated at build time
# whose lengths (and twists) are parameters, so that the test draws random arms of each family.
foreach(arm ik_pieper ik_parallel ik_wrist_first ik_parallel_35 ik_parallel_13 ik_parallel_46
        ik_cylindrical ik_gantry ik_five_wrist ik_five_parallel ik_five_wrist_rows ik_skew_scara)
  kinegen_generate(${arm}_kin SPEC ${CMAKE_CURRENT_LIST_DIR}/robots/${arm}.yaml
                   OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/test_robots/${arm})
endforeach()
kinegen_ik_test(ik_closed_form_test)
target_link_libraries(ik_closed_form_test PRIVATE ik_pieper_kin ik_parallel_kin ik_wrist_first_kin
                                                  ik_parallel_35_kin ik_parallel_13_kin
                                                  ik_parallel_46_kin ik_cylindrical_kin ik_gantry_kin
                                                  ik_five_wrist_kin ik_five_parallel_kin
                                                  ik_five_wrist_rows_kin ik_skew_scara_kin)
# The missing-solution count with issue 14's 500 DLS starts per pose only without sanitizers
# (about 3 s per robot in Release; ten times that under ASan).
if(NOT KINEGEN_SANITIZE)
  target_compile_definitions(ik_closed_form_test PRIVATE KINEGEN_IK_MISSING_STARTS=500)
endif()
# The same test (inverse<double> and inverse<float>) under clang++ with -Wpedantic -Werror.
if(KINEGEN_CLANGXX)
  add_test(NAME ik_closed_form_compiles_with_clang
    COMMAND ${KINEGEN_CLANGXX} -std=c++20 -fsyntax-only -Wall -Wextra -Wpedantic -Werror
            -I${PROJECT_SOURCE_DIR}/generated -I${PROJECT_SOURCE_DIR}/runtime/include
            -I${CMAKE_CURRENT_BINARY_DIR}/test_robots/ik_pieper
            -I${CMAKE_CURRENT_BINARY_DIR}/test_robots/ik_parallel
            -I${CMAKE_CURRENT_BINARY_DIR}/test_robots/ik_wrist_first
            -I${CMAKE_CURRENT_BINARY_DIR}/test_robots/ik_parallel_35
            -I${CMAKE_CURRENT_BINARY_DIR}/test_robots/ik_parallel_13
            -I${CMAKE_CURRENT_BINARY_DIR}/test_robots/ik_parallel_46
            -I${CMAKE_CURRENT_BINARY_DIR}/test_robots/ik_cylindrical
            -I${CMAKE_CURRENT_BINARY_DIR}/test_robots/ik_gantry
            -I${CMAKE_CURRENT_BINARY_DIR}/test_robots/ik_five_wrist
            -I${CMAKE_CURRENT_BINARY_DIR}/test_robots/ik_five_parallel
            -I${CMAKE_CURRENT_BINARY_DIR}/test_robots/ik_five_wrist_rows
            -I${CMAKE_CURRENT_BINARY_DIR}/test_robots/ik_skew_scara
            -isystem /usr/include/eigen3 ${CMAKE_CURRENT_LIST_DIR}/ik_closed_form_test.cpp)
endif()

# Free-joint inverse() of seven-joint arms: iiwa7 and the Panda from generated/, and an S-R-S test
# arm generated at build time whose lengths, offsets and twists are parameters (random arms).
kinegen_generate(ik_srs_kin SPEC ${CMAKE_CURRENT_LIST_DIR}/robots/ik_srs.yaml
                 OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/test_robots/ik_srs)
# And a seven-joint arm of general geometry: no joint leaves a closed form, so its six others take
# the general 6R path on the emitted equations, in the free joint's value.
kinegen_generate(ik_free_general_kin SPEC ${CMAKE_CURRENT_LIST_DIR}/robots/ik_free_general.yaml
                 OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/test_robots/ik_free_general)
kinegen_ik_test(ik_free_joint_test)
target_link_libraries(ik_free_joint_test PRIVATE ik_srs_kin ik_free_general_kin)
if(NOT KINEGEN_SANITIZE)
  target_compile_definitions(ik_free_joint_test PRIVATE KINEGEN_IK_MISSING_STARTS=500)
endif()
# The free-joint inverse() (double and float) under clang++ with -Wpedantic -Werror, in the
# Release stage only (the sanitizer stage builds with clang++ already).
if(KINEGEN_CLANGXX AND NOT KINEGEN_SANITIZE)
  add_test(NAME ik_free_joint_compiles_with_clang
    COMMAND ${KINEGEN_CLANGXX} -std=c++20 -fsyntax-only -Wall -Wextra -Wpedantic -Werror
            -I${PROJECT_SOURCE_DIR}/generated -I${PROJECT_SOURCE_DIR}/runtime/include
            -I${CMAKE_CURRENT_BINARY_DIR}/test_robots/ik_srs
            -I${CMAKE_CURRENT_BINARY_DIR}/test_robots/ik_free_general
            -isystem /usr/include/eigen3 ${CMAKE_CURRENT_LIST_DIR}/ik_free_joint_test.cpp)
endif()

# The general 6R inverse kinematics (issue 15): the runtime solver on random standard-DH arms, a
# Jaco-like arm and Manocha and Canny's published example; in Release also the generated inverse() of
# tests/robots/ik_general (its analysis takes about 25 s and its header is large, so the
# sanitizer stage, which runs the same solver above, skips it) and the 500-start DLS count.
kinegen_ik_test(ik_general_6r_test)
kinegen_ik_test(small_householder_test)
if(NOT KINEGEN_SANITIZE)
  kinegen_generate(ik_general_kin SPEC ${CMAKE_CURRENT_LIST_DIR}/robots/ik_general.yaml
                   OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/test_robots/ik_general)
  target_link_libraries(ik_general_6r_test PRIVATE ik_general_kin)
  target_compile_definitions(ik_general_6r_test PRIVATE KINEGEN_IK_MISSING_STARTS=500
                                                        KINEGEN_IK_GENERAL_HEADER)
  # The generated general 6R header (its factor names are string literals beyond the 65,536
  # characters the standard asks for) and the solver under clang++ with -Wpedantic -Werror.
  if(KINEGEN_CLANGXX)
    add_test(NAME ik_general_6r_compiles_with_clang
      COMMAND ${KINEGEN_CLANGXX} -std=c++20 -fsyntax-only -Wall -Wextra -Wpedantic -Werror
              -DKINEGEN_IK_GENERAL_HEADER -I${PROJECT_SOURCE_DIR}/runtime/include
              -I${PROJECT_SOURCE_DIR}/generated
              -I${CMAKE_CURRENT_BINARY_DIR}/test_robots/ik_general -I${CMAKE_CURRENT_LIST_DIR}
              -isystem /usr/include/eigen3 ${CMAKE_CURRENT_LIST_DIR}/ik_general_6r_test.cpp)
  endif()
endif()

# A UR5 with two axes written negative: ../shared/urdf/ur5.urdf (read there at configure time)
# with the axes of shoulder_pan_joint and wrist_2_joint turned to "0 0 -1", so that those joints
# turn the other way. inverse() once kept the axes' written direction and found no solution.
if(EXISTS ${KINEGEN_SHARED_URDF_DIR}/ur5.urdf)
  file(READ ${KINEGEN_SHARED_URDF_DIR}/ur5.urdf ur5_text)
  foreach(joint shoulder_pan_joint wrist_2_joint)
    string(FIND "${ur5_text}" "name=\"${joint}\"" at)
    string(SUBSTRING "${ur5_text}" 0 ${at} head)
    string(SUBSTRING "${ur5_text}" ${at} -1 tail)
    string(FIND "${tail}" "<axis xyz=\"0 0 1\"/>" axis_at)
    if(at LESS 0 OR axis_at LESS 0)
      message(FATAL_ERROR "ur5.urdf: no axis \"0 0 1\" after joint ${joint}")
    endif()
    string(SUBSTRING "${tail}" 0 ${axis_at} before)
    string(LENGTH "<axis xyz=\"0 0 1\"/>" axis_length)
    math(EXPR after_at "${axis_at} + ${axis_length}")
    string(SUBSTRING "${tail}" ${after_at} -1 after)
    set(ur5_text "${head}${before}<axis xyz=\"0 0 -1\"/>${after}")
  endforeach()
  set(ur5_flipped ${CMAKE_CURRENT_BINARY_DIR}/test_robots/ur5_flipped_axes.urdf)
  file(WRITE ${ur5_flipped} "${ur5_text}")
  kinegen_generate(ur5_flipped_kin SPEC ${ur5_flipped} BASE base_link TIP tool0 NAME ur5_flipped
                   OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/test_robots/ur5_flipped)
  kinegen_ik_test(ik_urdf_axes_test)
  target_link_libraries(ik_urdf_axes_test PRIVATE ur5_flipped_kin)
endif()
