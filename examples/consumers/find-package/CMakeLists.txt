# fixel installed with `cmake --install <fixel build> --prefix <dir>`, found through its
# CMake package: configure this project with -DCMAKE_PREFIX_PATH=<dir>.
cmake_minimum_required(VERSION 3.16)
project(fixel_consumer_find_package LANGUAGES CXX)

find_package(fixel 0.1 CONFIG REQUIRED)

add_executable(fixel_cube ${CMAKE_CURRENT_LIST_DIR}/../common/main.cpp)
target_include_directories(fixel_cube PRIVATE ${CMAKE_CURRENT_LIST_DIR}/../common)
target_link_libraries(fixel_cube PRIVATE fixel::core)
