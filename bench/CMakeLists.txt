# Benchmarks (KINEGEN_BUILD_BENCH=ON). Timing is never a test: bench/run_eval.py and
# bench/generation_bench.py run them and write the tables of bench/RESULTS.md. The only ctest
# here is a smoke test that the benchmark binary runs at all.
find_package(benchmark REQUIRED)
# orocos_kdl ships no imported target, only a library name and include dirs.
find_package(orocos_kdl REQUIRED)
include(CheckCXXCompilerFlag)

# bench_robots.cpp first: where inline code is compiled in several objects, the linker keeps the
# first copy, and that one must be the one built without -mavx2/-mavx512f.
add_executable(kinegen_kinematics_bench bench_robots.cpp kinematics_bench.cpp)
target_include_directories(kinegen_kinematics_bench PRIVATE ${PROJECT_SOURCE_DIR}/generated)
target_include_directories(kinegen_kinematics_bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(kinegen_kinematics_bench PRIVATE kinegen::runtime benchmark::benchmark ${orocos_kdl_LIBRARIES})
target_compile_options(kinegen_kinematics_bench PRIVATE ${KINEGEN_WARNINGS} -Wpedantic)
# KINEGEN_BENCH_NATIVE: build the evaluation benchmark for this CPU (-march=native), to show what
# the generated code gains from AVX/FMA; KDL stays the distribution's generic build.
option(KINEGEN_BENCH_NATIVE "Build kinegen_kinematics_bench with -march=native" OFF)
if(KINEGEN_BENCH_NATIVE)
  target_compile_options(kinegen_kinematics_bench PRIVATE -march=native)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 false positive inside avx512fintrin.h (_mm512_undefined_pd) when Eigen uses AVX-512.
    target_compile_options(kinegen_kinematics_bench PRIVATE -Wno-maybe-uninitialized)
  endif()
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" kinegen_bench_config)
set(kinegen_bench_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${kinegen_bench_config}}")
if(KINEGEN_BENCH_NATIVE)
  string(APPEND kinegen_bench_flags " -march=native")
endif()
string(STRIP "${kinegen_bench_flags}" kinegen_bench_flags)
target_compile_definitions(kinegen_kinematics_bench PRIVATE KINEGEN_BENCH_CXX_FLAGS="${kinegen_bench_flags}")

# Double-precision SIMD batches need a vector sin/cos: glibc's libmvec, called directly from
# translation units built for AVX2 / AVX-512 (run only where the CPU has them).
find_library(KINEGEN_LIBMVEC NAMES mvec libmvec.so.1)
check_cxx_compiler_flag("-mavx2 -mfma" KINEGEN_HAVE_MAVX2)
check_cxx_compiler_flag("-mavx512f" KINEGEN_HAVE_MAVX512F)
if(KINEGEN_LIBMVEC AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  if(KINEGEN_HAVE_MAVX2)
    target_sources(kinegen_kinematics_bench PRIVATE batch_mvec_avx2.cpp)
    set_source_files_properties(batch_mvec_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
    target_compile_definitions(kinegen_kinematics_bench PRIVATE KINEGEN_BENCH_MVEC_AVX2=1)
  endif()
  if(KINEGEN_HAVE_MAVX512F)
    target_sources(kinegen_kinematics_bench PRIVATE batch_mvec_avx512.cpp)
    set_source_files_properties(batch_mvec_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f")
    target_compile_definitions(kinegen_kinematics_bench PRIVATE KINEGEN_BENCH_MVEC_AVX512=1)
  endif()
  target_link_libraries(kinegen_kinematics_bench PRIVATE ${KINEGEN_LIBMVEC})
endif()

# Instructions per call under callgrind (driven by bench/instruction_counts.py): deterministic,
# unlike times on a shared machine.
add_executable(kinegen_instruction_counts bench_robots.cpp instruction_counts.cpp)
target_include_directories(kinegen_instruction_counts PRIVATE ${PROJECT_SOURCE_DIR}/generated)
target_include_directories(kinegen_instruction_counts SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(kinegen_instruction_counts PRIVATE kinegen::runtime ${orocos_kdl_LIBRARIES})
target_compile_options(kinegen_instruction_counts PRIVATE ${KINEGEN_WARNINGS} -Wpedantic)

# Generation time in process, per phase (driven by bench/generation_bench.py).
add_executable(kinegen_generation_bench generation_bench.cpp)
target_link_libraries(kinegen_generation_bench PRIVATE kinegen_core)
target_compile_options(kinegen_generation_bench PRIVATE ${KINEGEN_WARNINGS})

# The URDF route (import + analysis of ../shared/urdf/ur5.urdf) against the YAML route
# (robots/ur5.yaml), side by side.
add_executable(kinegen_urdf_bench urdf_bench.cpp)
target_link_libraries(kinegen_urdf_bench PRIVATE kinegen_core benchmark::benchmark)
target_compile_options(kinegen_urdf_bench PRIVATE ${KINEGEN_WARNINGS})
target_compile_definitions(kinegen_urdf_bench PRIVATE
  KINEGEN_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots"
  KINEGEN_SHARED_URDF_DIR="${PROJECT_SOURCE_DIR}/../shared/urdf")

# Second order: generated jacobian_dot / jacobian_dot_qd against KDL's ChainJntToJacDotSolver.
add_executable(kinegen_second_order_bench second_order_bench.cpp)
target_include_directories(kinegen_second_order_bench PRIVATE ${PROJECT_SOURCE_DIR}/generated)
target_include_directories(kinegen_second_order_bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(kinegen_second_order_bench
  PRIVATE kinegen::runtime benchmark::benchmark ${orocos_kdl_LIBRARIES})
target_compile_options(kinegen_second_order_bench PRIVATE ${KINEGEN_WARNINGS})

# Smoke test: the benchmark binary builds and every benchmark runs once, briefly.
if(KINEGEN_BUILD_TESTS)
  add_test(NAME bench_smoke
    COMMAND kinegen_kinematics_bench --benchmark_min_time=0.01)
  set_tests_properties(bench_smoke PROPERTIES TIMEOUT 300 LABELS bench)
  add_test(NAME urdf_bench_smoke COMMAND kinegen_urdf_bench --benchmark_min_time=0.01)
  add_test(NAME second_order_bench_smoke COMMAND kinegen_second_order_bench --benchmark_min_time=0.001)
  set_tests_properties(second_order_bench_smoke PROPERTIES TIMEOUT 300 LABELS bench)
  set_tests_properties(urdf_bench_smoke PROPERTIES TIMEOUT 300 LABELS bench)
endif()

# Another developer's IK benchmark plugs in here.
include(${CMAKE_CURRENT_SOURCE_DIR}/ik_bench.cmake OPTIONAL)
