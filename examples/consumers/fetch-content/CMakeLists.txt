# fixel through FetchContent. Here from a local checkout (FIXEL_SOURCE_DIR, no network);
# a real project would give GIT_REPOSITORY + GIT_TAG instead of SOURCE_DIR. As a
# subproject fixel configures only its core (FIXEL_CORE_ONLY defaults to ON there), so
# none of its host dependencies are needed. SOURCE_SUBDIR core works as well.
cmake_minimum_required(VERSION 3.25)
project(fixel_consumer_fetch_content LANGUAGES CXX)

include(FetchContent)
set(FIXEL_SOURCE_DIR ${CMAKE_CURRENT_LIST_DIR}/../../.. CACHE PATH "fixel source tree")
set(FIXEL_FETCH_SUBDIR "" CACHE STRING "SOURCE_SUBDIR to fetch (empty: the top level, or core)")
FetchContent_Declare(fixel SOURCE_DIR ${FIXEL_SOURCE_DIR} SOURCE_SUBDIR "${FIXEL_FETCH_SUBDIR}")
FetchContent_MakeAvailable(fixel)

add_executable(fixel_cube ${CMAKE_CURRENT_LIST_DIR}/../common/main.cpp)
target_include_directories(fixel_cube PRIVATE ${CMAKE_CURRENT_LIST_DIR}/../common)
target_link_libraries(fixel_cube PRIVATE fixel::core)
