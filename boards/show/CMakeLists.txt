# fixel_board_show: a board from boards.json made real (its panel driver on its
# host transport) or simulated (the same driver on the device simulators), and
# fixel-show, which renders a scene to it and reports fps and the split
# between render and transfer.
add_library(fixel_board_show STATIC simulated_board.cpp real_board.cpp)
target_include_directories(fixel_board_show PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_options(fixel_board_show PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel_board_show PUBLIC fixel::core fixel::fixel_devsim fixel_board_common fixel_board_usb
                      fixel_board_ft232h fixel_board_gud fixel_board_spidev fixel_board_fbdev)
fixel_register_board_lib(fixel_board_show)

add_executable(fixel-show fixel_show.cpp)
target_compile_options(fixel-show PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel-show PRIVATE fixel_board_show fixel::fixel_host CLI11::CLI11)

# fixel-sim panel (host_sim/src/cmd_panel.cpp, in fixel_host) shows a render on
# any board of boards.json through its simulated link.
if(TARGET fixel_host)
  target_link_libraries(fixel_host PUBLIC fixel_board_show)
endif()
