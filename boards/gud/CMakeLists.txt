# fixel_board_gud: host side of the GUD protocol (generic USB display, e.g.
# gud-pico), over the USB seam; tested against devsim's GUD device simulator.
add_library(fixel_board_gud STATIC gud_protocol.cpp gud_display.cpp)
target_include_directories(fixel_board_gud PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_options(fixel_board_gud PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel_board_gud PUBLIC fixel::core fixel_board_usb)
fixel_register_board_lib(fixel_board_gud)
