# fixel_board_fbdev: Linux frame buffer (/dev/fbN) as a fixel panel. The
# real-kernel test (tests/driver/fbdev_qemu.cpp) boots Debian's kernel under
# qemu-system-x86_64 with fixel-fbdev-demo in the initramfs.
add_library(fixel_board_fbdev STATIC fb_panel.cpp fb_device.cpp)
target_include_directories(fixel_board_fbdev PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_options(fixel_board_fbdev PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel_board_fbdev PUBLIC fixel::core)
fixel_register_board_lib(fixel_board_fbdev)
