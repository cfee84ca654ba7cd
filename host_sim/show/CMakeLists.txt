# The composition programs over the boards: a board of boards/boards.json made
# real (its panel driver on its host transport) or simulated (the same driver on
# the device simulators of host_sim/devsim), and the two programs that render a
# scene to one. Only these (and fixel-sim, which links fixel_sim_panel) link
# the transports' system libraries (libusb, libgpiod); fixel_host does not.
#   fixel_board_show  real_board + simulated_board: core, devsim, the transports
#   fixel_sim_panel   `fixel-sim panel`: fixel_host's render through a simulated board
#   fixel-show        render to a board, report fps and the render/transfer split
add_library(fixel_board_show STATIC simulated_board.cpp real_board.cpp)
target_include_directories(fixel_board_show PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_options(fixel_board_show PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel_board_show PUBLIC fixel::core fixel::fixel_devsim fixel_board_common fixel_board_usb
                      fixel_board_ft232h fixel_board_gud fixel_board_spidev fixel_board_fbdev)
fixel_register_board_lib(fixel_board_show)

add_library(fixel_sim_panel STATIC cmd_panel.cpp)
target_compile_options(fixel_sim_panel PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel_sim_panel PUBLIC fixel_board_show fixel::fixel_host nlohmann_json::nlohmann_json)
add_library(fixel::fixel_sim_panel ALIAS fixel_sim_panel)

add_executable(fixel-show fixel_show.cpp)
target_compile_options(fixel-show PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel-show PRIVATE fixel_board_show fixel::fixel_host CLI11::CLI11)
