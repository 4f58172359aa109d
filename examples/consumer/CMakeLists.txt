# A project that uses an installed kinegen: find_package, generate a robot at build time, link it.
cmake_minimum_required(VERSION 3.25)
project(kinegen_consumer CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(kinegen REQUIRED)

set(KINEGEN_SPEC "${CMAKE_CURRENT_SOURCE_DIR}/../../robots/ur5.yaml" CACHE FILEPATH "robot spec")
kinegen_generate(robot_kin SPEC "${KINEGEN_SPEC}")

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE robot_kin)
target_compile_options(consumer PRIVATE -Wall -Wextra -Wpedantic -Werror)
