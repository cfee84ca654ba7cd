# fixel_board_ft232h: FT232H (MPSSE) as an SPI bridge for DCS/SSD panels, over
# the USB seam. Pure protocol logic: it builds without libusb too (tests run
# it against the MPSSE simulator); the libusb port comes from fixel_board_usb.
add_library(fixel_board_ft232h STATIC mpsse.cpp ft232h_bus.cpp)
target_include_directories(fixel_board_ft232h PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_options(fixel_board_ft232h PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel_board_ft232h PUBLIC fixel::core fixel_board_usb fixel_board_common)
fixel_register_board_lib(fixel_board_ft232h)
