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

# driver.gud_dummy_hcd (the libusb transport against a real USB stack, boards/usb/vm/): its
# device side, fixel-ffs-gud-device, is devsim's GUD simulator behind Linux's FunctionFS, a
# static guest program of the test VM (from sources, without sanitizers).
if(FIXEL_WITH_LIBUSB AND TARGET fixel-gud-vm-host)
  add_executable(fixel-ffs-gud-device ffs_gud_device.cpp ${PROJECT_SOURCE_DIR}/host_sim/devsim/gud_sim.cpp
                 ${PROJECT_SOURCE_DIR}/boards/gud/gud_protocol.cpp)
  target_include_directories(fixel-ffs-gud-device PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..
                             ${PROJECT_SOURCE_DIR}/boards)
  target_compile_options(fixel-ffs-gud-device PRIVATE ${FIXEL_HOST_FLAGS} -O2 -fno-sanitize=all)
  target_link_options(fixel-ffs-gud-device PRIVATE -fno-sanitize=all -static -pthread)
  if(FIXEL_TESTS)
    add_test(NAME driver.gud_dummy_hcd
             COMMAND fixel-gud-qemu-test $<TARGET_FILE:fixel-ffs-gud-device> $<TARGET_FILE:fixel-gud-vm-host>
                     ${CMAKE_BINARY_DIR}/gud-qemu)
    set_tests_properties(driver.gud_dummy_hcd PROPERTIES LABELS driver SKIP_RETURN_CODE 77 TIMEOUT 240)
  endif()
endif()
