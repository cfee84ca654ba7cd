# fixel_board_common: what every Linux transport shares: the clock seam (real
# sleeps or a virtual clock for simulators) and the board description table
# (boards/boards.json) with its loader.
file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fixel_board_common STATIC ${srcs})
target_include_directories(fixel_board_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_options(fixel_board_common PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel_board_common PUBLIC fixel::core nlohmann_json::nlohmann_json)
target_compile_definitions(fixel_board_common PRIVATE FIXEL_BOARDS_JSON="${CMAKE_CURRENT_SOURCE_DIR}/../boards.json")
fixel_register_board_lib(fixel_board_common)
