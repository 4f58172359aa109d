cmake_minimum_required(VERSION 3.25)
project(kinegen VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(KINEGEN_WERROR "Treat warnings as errors" OFF)
option(KINEGEN_BUILD_TESTS "Build the tests" ON)
option(KINEGEN_BUILD_BENCH "Build the benchmarks" OFF)
option(KINEGEN_BUILD_EXAMPLES "Build the example programs and their ctests" ON)
option(KINEGEN_CTEST_PER_BINARY "One ctest per test binary instead of one per GoogleTest case" OFF)
option(KINEGEN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(KINEGEN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
set(KINEGEN_WARNINGS -Wall -Wextra)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports -Wrestrict false positives inside std::string concatenation (GCC bug 105329).
  list(APPEND KINEGEN_WARNINGS -Wno-restrict)
  if(KINEGEN_SANITIZE)
    # Under -fsanitize=address GCC 12 reports -Wmaybe-uninitialized false positives inside
    # std::regex and std::function (GCC bug 105616); the unsanitized -Werror build keeps the check.
    list(APPEND KINEGEN_WARNINGS -Wno-maybe-uninitialized)
  endif()
endif()
if(KINEGEN_WERROR)
  list(APPEND KINEGEN_WARNINGS -Werror)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(fmt REQUIRED)
find_package(tinyxml2 REQUIRED)

add_subdirectory(runtime)
add_subdirectory(generator)
include(cmake/KinegenGenerate.cmake)

# Package export: find_package(kinegen) gives kinegen::kinegen (the generator), kinegen::runtime
# and kinegen_generate().
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(KINEGEN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/kinegen)
install(EXPORT kinegenTargets NAMESPACE kinegen:: DESTINATION ${KINEGEN_CMAKE_DIR})
configure_package_config_file(cmake/kinegenConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/kinegenConfig.cmake INSTALL_DESTINATION ${KINEGEN_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/kinegenConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/kinegenConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/kinegenConfigVersion.cmake cmake/KinegenGenerate.cmake
  DESTINATION ${KINEGEN_CMAKE_DIR})

if(KINEGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(KINEGEN_BUILD_EXAMPLES)
    add_subdirectory(examples)
  endif()
endif()
if(KINEGEN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
