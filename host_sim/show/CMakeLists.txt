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

# The real-kernel USB tests (boards/usb/vm/): their device sides are devsim's
# simulators behind Linux's FunctionFS, static guest programs of the test VM
# (from sources, without sanitizers): fixel-ffs-gud-device (the GUD simulator)
# and fixel-ffs-ft232h-device (the FT232H MPSSE simulator + ST7789 panel).
#   driver.gud_dummy_hcd        GUD frame == host render; UDC unbound mid-frame
#   driver.ft232h_dummy_hcd     FT232H panel glass == host render; UDC unbound mid-frame
#   driver.usb_faults_dummy_hcd stall, halt, timeout, bad endpoints, both transports, one boot
if(FIXEL_WITH_LIBUSB AND TARGET fixel-gud-vm-host)
  set(_devsim ${PROJECT_SOURCE_DIR}/host_sim/devsim)
  add_executable(fixel-ffs-gud-device ffs_gud_device.cpp ffs_gadget.cpp ${_devsim}/gud_sim.cpp
                 ${PROJECT_SOURCE_DIR}/boards/gud/gud_protocol.cpp)
  add_executable(fixel-ffs-ft232h-device ffs_ft232h_device.cpp ffs_gadget.cpp ${_devsim}/ft232h_sim.cpp
                 ${_devsim}/dcs_panel_sim.cpp)
  foreach(_dev fixel-ffs-gud-device fixel-ffs-ft232h-device)
    target_include_directories(${_dev} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/.. ${PROJECT_SOURCE_DIR}/boards
                               ${PROJECT_SOURCE_DIR}/core/include)
    target_compile_options(${_dev} PRIVATE ${FIXEL_HOST_FLAGS} -O2 -fno-sanitize=all)
    target_link_options(${_dev} PRIVATE -fno-sanitize=all -static -pthread)
  endforeach()
  if(FIXEL_TESTS)
    add_test(NAME driver.gud_dummy_hcd
             COMMAND fixel-gud-qemu-test $<TARGET_FILE:fixel-ffs-gud-device> $<TARGET_FILE:fixel-gud-vm-host>
                     ${CMAKE_BINARY_DIR}/gud-qemu)
    add_test(NAME driver.ft232h_dummy_hcd
             COMMAND fixel-ft232h-qemu-test $<TARGET_FILE:fixel-ffs-ft232h-device>
                     $<TARGET_FILE:fixel-ft232h-vm-host> ${CMAKE_BINARY_DIR}/ft232h-qemu)
    add_test(NAME driver.usb_faults_dummy_hcd
             COMMAND fixel-usb-faults-qemu-test $<TARGET_FILE:fixel-ffs-gud-device> $<TARGET_FILE:fixel-gud-vm-host>
                     $<TARGET_FILE:fixel-ffs-ft232h-device> $<TARGET_FILE:fixel-ft232h-vm-host>
                     ${CMAKE_BINARY_DIR}/usb-faults-qemu)
    set_tests_properties(driver.gud_dummy_hcd driver.ft232h_dummy_hcd driver.usb_faults_dummy_hcd PROPERTIES
                         LABELS driver SKIP_RETURN_CODE 77 TIMEOUT 240 RESOURCE_LOCK usb_qemu_kernel)
  endif()
endif()
