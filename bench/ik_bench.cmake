# IK benchmark (kinegen IkSolver vs KDL ChainIkSolverPos_LMA); include()d by bench/CMakeLists.txt.
# Uses the robot traits of tests/ik_robots.hpp, so the benchmark and the tests solve the same
# problems with the same bindings.
find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)

add_executable(kinegen_ik_bench ${CMAKE_CURRENT_LIST_DIR}/ik_bench.cpp)
target_include_directories(kinegen_ik_bench PRIVATE ${PROJECT_SOURCE_DIR}/generated
                                                    ${PROJECT_SOURCE_DIR}/tests)
target_include_directories(kinegen_ik_bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(kinegen_ik_bench
  PRIVATE kinegen::runtime benchmark::benchmark ${orocos_kdl_LIBRARIES})
target_compile_options(kinegen_ik_bench PRIVATE ${KINEGEN_WARNINGS})

if(KINEGEN_BUILD_TESTS)
  add_test(NAME ik_bench_smoke
    COMMAND kinegen_ik_bench --trials=20 --benchmark_min_time=0.001 --benchmark_format=csv)
  set_tests_properties(ik_bench_smoke PROPERTIES TIMEOUT 300 LABELS bench)
endif()
