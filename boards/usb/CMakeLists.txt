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

# driver.gud_dummy_hcd: the libusb transport against a real USB stack (vm/):
# a GUD device on FunctionFS + dummy_hcd inside Debian's kernel under QEMU,
# and fixel's GUD host side on libusb in the same VM. Both guest programs are
# built from sources without sanitizers (they run in the VM's initramfs): the
# device statically, the host dynamically (Debian has no static libudev, which
# libusb-1.0.a needs), taking its shared libraries along. The device plays the
# device simulator, so it and the test that puts the two together are in
# host_sim/show/ (above the device simulators); here are the host side and the
# VM runner.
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
  target_compile_definitions(fixel-gud-vm-host PRIVATE FIXEL_WITH_LIBUSB=1)
  target_compile_options(fixel-gud-vm-host PRIVATE ${_vm_flags})
  target_link_options(fixel-gud-vm-host PRIVATE -fno-sanitize=all)
  target_link_libraries(fixel-gud-vm-host PRIVATE PkgConfig::LIBUSB)

  add_executable(fixel-gud-qemu-test vm/qemu_gud_test.cpp)
  target_compile_options(fixel-gud-qemu-test PRIVATE ${FIXEL_HOST_FLAGS})
  target_link_libraries(fixel-gud-qemu-test PRIVATE fixel_board_fbdev_scene fixel_board_common fixel::core)
endif()
