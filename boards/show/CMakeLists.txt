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

# The statically linked program the fbdev test boots in a real kernel. Built
# from sources without sanitizers (a static binary cannot carry ASan).
set(_core ${PROJECT_SOURCE_DIR}/core/src)
add_executable(fixel-fbdev-demo fbdev_demo.cpp ../fbdev/fb_panel.cpp ../fbdev/fb_device.cpp
               ${_core}/pixel_format.cpp ${_core}/display/panel.cpp ${_core}/display/init_seq.cpp)
target_include_directories(fixel-fbdev-demo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/.. ${PROJECT_SOURCE_DIR}/core/include)
target_compile_options(fixel-fbdev-demo PRIVATE ${FIXEL_HOST_FLAGS} -fno-sanitize=all)
target_link_options(fixel-fbdev-demo PRIVATE -fno-sanitize=all -static)

add_executable(fixel-fbdev-qemu-test ../fbdev/qemu_fbdev_test.cpp)
target_compile_options(fixel-fbdev-qemu-test PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel-fbdev-qemu-test PRIVATE fixel::core)
add_test(NAME driver.fbdev_qemu
         COMMAND fixel-fbdev-qemu-test $<TARGET_FILE:fixel-fbdev-demo> ${CMAKE_BINARY_DIR}/fbdev-qemu)
set_tests_properties(driver.fbdev_qemu PROPERTIES
                     LABELS driver SKIP_RETURN_CODE 77 TIMEOUT 240)

# fixel-sim panel (host_sim/cli) shows a render on a board's simulated panel.
if(TARGET fixel-sim)
  target_link_libraries(fixel-sim PRIVATE fixel_board_show)
endif()
