# Runtime reference tests; include()d from tests/CMakeLists.txt after enable_testing() and after
# the kinegen_runtime target exists.
find_package(GTest REQUIRED)
# orocos_kdl ships no imported target, only a library name and include dirs.
find_package(orocos_kdl REQUIRED)
include(GoogleTest)

add_executable(runtime_reference_test ${CMAKE_CURRENT_LIST_DIR}/runtime_reference_test.cpp)
target_include_directories(runtime_reference_test SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(runtime_reference_test
  PRIVATE kinegen::runtime GTest::gtest_main ${orocos_kdl_LIBRARIES})
kinegen_use_test_pch(runtime_reference_test)
kinegen_add_gtests(runtime_reference_test)
