# One test executable per committed generated robot, and a check that generated/ is exactly what
# the generator makes from robots/ today.
find_program(KINEGEN_CLANGXX NAMES clang++ clang++-14)
file(GLOB kinegen_generated_headers ${PROJECT_SOURCE_DIR}/generated/kinegen/robots/*_spec.hpp)
list(SORT kinegen_generated_headers)
foreach(spec_header ${kinegen_generated_headers})
  get_filename_component(ROBOT ${spec_header} NAME_WE)
  string(REGEX REPLACE "_spec$" "" ROBOT ${ROBOT})
  file(STRINGS ${PROJECT_SOURCE_DIR}/generated/kinegen/robots/${ROBOT}.hpp has_det REGEX "num_singular_factors =")
  if(has_det)
    set(KG_SQUARE 1)
  else()
    set(KG_SQUARE 0)
  endif()
  configure_file(generated_robot_test.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated_${ROBOT}_test.cpp @ONLY)
  add_executable(generated_${ROBOT}_test ${CMAKE_CURRENT_BINARY_DIR}/generated_${ROBOT}_test.cpp)
  target_include_directories(generated_${ROBOT}_test PRIVATE ${PROJECT_SOURCE_DIR}/generated)
  target_link_libraries(generated_${ROBOT}_test PRIVATE kinegen::runtime GTest::gtest_main ${orocos_kdl_LIBRARIES})
  target_include_directories(generated_${ROBOT}_test SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_compile_options(generated_${ROBOT}_test PRIVATE ${KINEGEN_WARNINGS} -Wpedantic)
  gtest_discover_tests(generated_${ROBOT}_test)
  # The same code, every scalar type, under clang++ with -Wpedantic -Werror as well.
  if(KINEGEN_CLANGXX)
    add_test(NAME generated_${ROBOT}_compiles_with_clang
      COMMAND ${KINEGEN_CLANGXX} -std=c++20 -fsyntax-only -Wall -Wextra -Wpedantic -Werror
              -I${PROJECT_SOURCE_DIR}/generated -I${PROJECT_SOURCE_DIR}/runtime/include
              -isystem /usr/include/eigen3
              ${CMAKE_CURRENT_BINARY_DIR}/generated_${ROBOT}_test.cpp)
  endif()
endforeach()

add_test(NAME generated_files_are_fresh
  COMMAND ${CMAKE_COMMAND} -DKINEGEN=$<TARGET_FILE:kinegen> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/fresh_generated -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generated_fresh.cmake)
