# One test executable per committed generated robot, and a check that generated/ is exactly what
# the generator makes from robots/ today.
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
  target_link_libraries(generated_${ROBOT}_test PRIVATE kinegen::runtime GTest::gtest_main)
  target_compile_options(generated_${ROBOT}_test PRIVATE ${KINEGEN_WARNINGS} -Wpedantic)
  gtest_discover_tests(generated_${ROBOT}_test)
endforeach()

add_test(NAME generated_files_are_fresh
  COMMAND ${CMAKE_COMMAND} -DKINEGEN=$<TARGET_FILE:kinegen> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/fresh_generated -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generated_fresh.cmake)
