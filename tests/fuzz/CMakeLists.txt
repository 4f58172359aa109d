# A separate small project: the libFuzzer target over the spec parser and the lowering.
# Built with clang only (-fsanitize=fuzzer,address,undefined); tests/CMakeLists.txt builds and
# runs it from ctest when clang++ is available, or configure it by hand:
#   cmake -S tests/fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ && ninja -C build-fuzz
cmake_minimum_required(VERSION 3.25)
project(kinegen_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz target needs clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

get_filename_component(KINEGEN_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)

set(sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
# Every file of the spec parser (it is split by job: YAML guard, value grammar, names, front ends)
# and the core both targets lower into, compiled once for both.
file(GLOB spec_sources CONFIGURE_DEPENDS ${KINEGEN_ROOT}/generator/spec/*.cpp)
add_library(fuzz_core OBJECT
  ${spec_sources}
  ${KINEGEN_ROOT}/generator/model/arm_model.cpp
  ${KINEGEN_ROOT}/generator/api/generated_api.cpp
  ${KINEGEN_ROOT}/generator/symbolic/ring.cpp
  ${KINEGEN_ROOT}/generator/symbolic/canonical.cpp
  ${KINEGEN_ROOT}/generator/symbolic/numeric_eval.cpp
  ${KINEGEN_ROOT}/generator/symbolic/chain.cpp
  ${KINEGEN_ROOT}/generator/symbolic/kinematics.cpp
  ${KINEGEN_ROOT}/generator/symbolic/flint_form.cpp
  ${KINEGEN_ROOT}/generator/symbolic/flint_poly.cpp
  ${KINEGEN_ROOT}/generator/symbolic/irreducible.cpp
  ${KINEGEN_ROOT}/generator/symbolic/budget.cpp)
target_include_directories(fuzz_core PUBLIC ${KINEGEN_ROOT}/generator)
target_compile_options(fuzz_core PUBLIC ${sanitizers} -Wall -Wextra)
# FLINT: the determinant frame search counts terms in it (kinematics.cpp); no pkg-config file.
find_path(FLINT_INCLUDE_DIR flint/fmpz_mpoly_factor.h REQUIRED)
find_library(FLINT_LIBRARY flint REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
target_include_directories(fuzz_core SYSTEM PUBLIC ${FLINT_INCLUDE_DIR})
target_link_libraries(fuzz_core PUBLIC PkgConfig::GINAC yaml-cpp fmt::fmt ${FLINT_LIBRARY}
                      ${GMP_LIBRARY})

add_executable(spec_fuzzer fuzz_spec.cpp)
target_link_options(spec_fuzzer PRIVATE ${sanitizers})
target_link_libraries(spec_fuzzer PRIVATE fuzz_core)

# The URDF importer (urdf_*.cpp; kinegen convert's DH extraction is not the importer).
find_package(tinyxml2 REQUIRED)
file(GLOB urdf_sources CONFIGURE_DEPENDS ${KINEGEN_ROOT}/generator/urdf/urdf_*.cpp)
add_executable(urdf_fuzzer fuzz_urdf.cpp ${urdf_sources})
target_link_options(urdf_fuzzer PRIVATE ${sanitizers})
target_link_libraries(urdf_fuzzer PRIVATE fuzz_core tinyxml2::tinyxml2)
