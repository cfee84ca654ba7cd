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

# The real-kernel USB tests (vm/): driver.gud_dummy_hcd, driver.ft232h_dummy_hcd
# and driver.usb_faults_dummy_hcd put the libusb transports against a real USB
# stack: a device on FunctionFS + dummy_hcd inside Debian's kernel under QEMU,
# and fixel's host side on libusb in the same VM. The guest programs are
# built from sources without sanitizers (they run in the VM's initramfs): the
# devices statically, the hosts dynamically (Debian has no static libudev,
# which libusb-1.0.a needs), taking their shared libraries along. The devices
# play the device simulators, so they and the tests' registration are in
# host_sim/show/ (above the device simulators); here are the host sides and
# the VM runners.
if(FIXEL_WITH_LIBUSB AND TARGET fixel_board_fbdev_scene)
  set(_vm_gen ${CMAKE_BINARY_DIR}/generated/fbdev)
  set(_vm_flags ${FIXEL_HOST_FLAGS} -O2 -fno-sanitize=all)
  file(GLOB_RECURSE _vm_core_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/src/*.cpp)
  add_executable(fixel-gud-vm-host vm/gud_vm_host.cpp usb_port.cpp libusb_port.cpp
                 ${PROJECT_SOURCE_DIR}/boards/gud/gud_display.cpp ${PROJECT_SOURCE_DIR}/boards/gud/gud_protocol.cpp
                 ${PROJECT_SOURCE_DIR}/boards/fbdev/fb_scene.cpp ${_vm_core_srcs})
  add_dependencies(fixel-gud-vm-host fixel_board_fbdev_scene)  # generates fb_scene_data.hpp
  target_include_directories(fixel-gud-vm-host PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/.. ${_vm_gen}
                             ${PROJECT_SOURCE_DIR}/core/include)

  # The FT232H test's scene: fb_scene.cpp over the same default.json converted
  # at the ST7789's 240x240 in its RGB565 big-endian (a second fb_scene_data.hpp).
  set(_ft_gen ${CMAKE_BINARY_DIR}/generated/ft232h_scene)
  add_custom_command(OUTPUT ${_ft_gen}/fb_scene_data.hpp
    COMMAND fixel-scenegen --scene ${PROJECT_SOURCE_DIR}/host_sim/scenes/default.json --width 240 --height 240
            --format rgb565_be --name fbdev_default --out ${_ft_gen}/fb_scene_data.hpp
    DEPENDS fixel-scenegen ${PROJECT_SOURCE_DIR}/host_sim/scenes/default.json
    COMMENT "fixel-scenegen default.json (240x240 rgb565_be) -> ft232h_scene/fb_scene_data.hpp")
  add_library(fixel_board_ft232h_scene STATIC ${PROJECT_SOURCE_DIR}/boards/fbdev/fb_scene.cpp
              ${_ft_gen}/fb_scene_data.hpp)
  target_include_directories(fixel_board_ft232h_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. PRIVATE ${_ft_gen})
  target_compile_options(fixel_board_ft232h_scene PRIVATE ${FIXEL_HOST_FLAGS})
  target_link_libraries(fixel_board_ft232h_scene PUBLIC fixel::core)
  add_executable(fixel-ft232h-vm-host vm/ft232h_vm_host.cpp usb_port.cpp libusb_port.cpp
                 ${PROJECT_SOURCE_DIR}/boards/ft232h/ft232h_bus.cpp ${PROJECT_SOURCE_DIR}/boards/ft232h/mpsse.cpp
                 ${PROJECT_SOURCE_DIR}/boards/common/clock.cpp ${PROJECT_SOURCE_DIR}/boards/fbdev/fb_scene.cpp
                 ${_ft_gen}/fb_scene_data.hpp ${_vm_core_srcs})
  target_include_directories(fixel-ft232h-vm-host PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/.. ${_ft_gen}
                             ${PROJECT_SOURCE_DIR}/core/include)
  foreach(_host fixel-gud-vm-host fixel-ft232h-vm-host)
    target_compile_definitions(${_host} PRIVATE FIXEL_WITH_LIBUSB=1)
    target_compile_options(${_host} PRIVATE ${_vm_flags})
    target_link_options(${_host} PRIVATE -fno-sanitize=all)
    target_link_libraries(${_host} PRIVATE PkgConfig::LIBUSB)
  endforeach()

  add_library(fixel_usb_gadget_vm STATIC vm/gadget_vm.cpp)
  target_include_directories(fixel_usb_gadget_vm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_options(fixel_usb_gadget_vm PRIVATE ${FIXEL_HOST_FLAGS})
  target_link_libraries(fixel_usb_gadget_vm PUBLIC fixel_board_common fixel::core)
  add_executable(fixel-gud-qemu-test vm/qemu_gud_test.cpp)
  target_link_libraries(fixel-gud-qemu-test PRIVATE fixel_board_fbdev_scene fixel_usb_gadget_vm fixel::core)
  add_executable(fixel-ft232h-qemu-test vm/qemu_ft232h_test.cpp)
  target_link_libraries(fixel-ft232h-qemu-test PRIVATE fixel_board_ft232h_scene fixel_usb_gadget_vm fixel::core)
  add_executable(fixel-usb-faults-qemu-test vm/qemu_usb_faults_test.cpp)
  target_link_libraries(fixel-usb-faults-qemu-test PRIVATE fixel_usb_gadget_vm fixel::core)
  foreach(_t fixel-gud-qemu-test fixel-ft232h-qemu-test fixel-usb-faults-qemu-test)
    target_compile_options(${_t} PRIVATE ${FIXEL_HOST_FLAGS})
  endforeach()
endif()
