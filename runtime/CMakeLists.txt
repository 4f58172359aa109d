# kinegen runtime: header-only numeric reference kinematics (Eigen only). It must not depend on
# anything in generator/, so that it stays an independent check of the generated code.
include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(kinegen_runtime INTERFACE)
add_library(kinegen::runtime ALIAS kinegen_runtime)
set_target_properties(kinegen_runtime PROPERTIES EXPORT_NAME runtime)
target_compile_features(kinegen_runtime INTERFACE cxx_std_20)
target_include_directories(kinegen_runtime INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(kinegen_runtime INTERFACE Eigen3::Eigen)

install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
# The top level decides whether and where to install(EXPORT kinegenTargets ...).
install(TARGETS kinegen_runtime EXPORT kinegenTargets)
