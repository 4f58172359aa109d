# UR5 resolved-rate motion past the wrist singularity (see main.cpp); exits non-zero if any of
# its checks fails.
add_executable(ur5_resolved_rate ${CMAKE_CURRENT_LIST_DIR}/main.cpp)
target_include_directories(ur5_resolved_rate PRIVATE ${PROJECT_SOURCE_DIR}/generated)
target_link_libraries(ur5_resolved_rate PRIVATE kinegen::runtime)
target_compile_options(ur5_resolved_rate PRIVATE ${KINEGEN_WARNINGS})
add_test(NAME example_ur5_resolved_rate COMMAND ur5_resolved_rate)
