# A firmware-style project that builds fixel's core from source next to its own code:
#   add_subdirectory(<fixel>/core)  ->  target fixel::core
# Nothing of fixel's host side (host_sim, tests, their libraries) is configured.
cmake_minimum_required(VERSION 3.16)
project(fixel_consumer_add_subdirectory LANGUAGES CXX)

set(FIXEL_SOURCE_DIR ${CMAKE_CURRENT_LIST_DIR}/../../.. CACHE PATH "fixel source tree")
add_subdirectory(${FIXEL_SOURCE_DIR}/core fixel_core)

add_executable(fixel_cube ${CMAKE_CURRENT_LIST_DIR}/../common/main.cpp)
target_include_directories(fixel_cube PRIVATE ${CMAKE_CURRENT_LIST_DIR}/../common)
target_link_libraries(fixel_cube PRIVATE fixel::core)
