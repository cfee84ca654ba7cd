# fixel-bake's header, compiled: fixel-bake runs at build time on the shipped house model;
#   bake.header_frame       renders the baked arrays with the core and the same OBJ through
#                           the host path (tests/data/bake/house.json, crease_deg 30) and
#                           compares the two frame hashes;
#   bake.header_standalone  the header compiled with the core's headers and library only.
# The Catch2 cases of fixel-bake and the crease normals are tests/unit/hostsim_bake.cpp and
# tests/unit/hostsim_normals.cpp.
set(_baked ${CMAKE_CURRENT_BINARY_DIR}/generated/house_baked.h)
add_custom_command(OUTPUT ${_baked}
  COMMAND fixel-bake ${PROJECT_SOURCE_DIR}/host_sim/scenes/models/house.obj --crease 30 --name house
          -o ${_baked}
  DEPENDS fixel-bake ${PROJECT_SOURCE_DIR}/host_sim/scenes/models/house.obj
  COMMENT "fixel-bake house.obj -> house_baked.h"
  VERBATIM)
add_custom_target(bake_test_header DEPENDS ${_baked})

add_executable(test_bake_header_frame header_frame.cpp)
add_dependencies(test_bake_header_frame bake_test_header)
target_include_directories(test_bake_header_frame PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_options(test_bake_header_frame PRIVATE ${FIXEL_HOST_FLAGS})
target_compile_definitions(test_bake_header_frame PRIVATE
  FIXEL_BAKE_SCENE="${PROJECT_SOURCE_DIR}/tests/data/bake/house.json")
target_link_libraries(test_bake_header_frame PRIVATE fixel::fixel_host fixel::core)
add_test(NAME bake.header_frame COMMAND test_bake_header_frame)

add_executable(test_bake_header_standalone header_standalone.cpp)
add_dependencies(test_bake_header_standalone bake_test_header)
target_include_directories(test_bake_header_standalone PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_options(test_bake_header_standalone PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(test_bake_header_standalone PRIVATE fixel::core)
add_test(NAME bake.header_standalone COMMAND test_bake_header_standalone)
set_tests_properties(bake.header_frame bake.header_standalone PROPERTIES LABELS "unit;bake")
