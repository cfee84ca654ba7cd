# fixel_board_usb: the seam every libusb transport talks through (UsbPort),
# a fault-injecting wrapper for tests, and the real libusb-1.0 implementation
# when libusb was found (FIXEL_WITH_LIBUSB).
set(srcs usb_port.cpp fault_port.cpp)
if(FIXEL_WITH_LIBUSB)
  list(APPEND srcs libusb_port.cpp)
endif()
add_library(fixel_board_usb STATIC ${srcs})
target_include_directories(fixel_board_usb PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_options(fixel_board_usb PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel_board_usb PUBLIC fixel::core)
if(FIXEL_WITH_LIBUSB)
  target_compile_definitions(fixel_board_usb PUBLIC FIXEL_WITH_LIBUSB=1)
  target_link_libraries(fixel_board_usb PRIVATE PkgConfig::LIBUSB)
endif()
fixel_register_board_lib(fixel_board_usb)
