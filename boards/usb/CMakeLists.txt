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
# libusb-1.0.a needs), taking its shared libraries along.
if(FIXEL_WITH_LIBUSB AND TARGET fixel_board_fbdev_scene)
  set(_vm_gen ${CMAKE_BINARY_DIR}/generated/fbdev)
  set(_vm_flags ${FIXEL_HOST_FLAGS} -O2 -fno-sanitize=all)
  add_executable(fixel-ffs-gud-device vm/ffs_gud_device.cpp ${PROJECT_SOURCE_DIR}/host_sim/devsim/gud_sim.cpp
                 ${PROJECT_SOURCE_DIR}/boards/gud/gud_protocol.cpp)
  target_include_directories(fixel-ffs-gud-device PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/.. ${PROJECT_SOURCE_DIR}/host_sim)
  target_compile_options(fixel-ffs-gud-device PRIVATE ${_vm_flags})
  target_link_options(fixel-ffs-gud-device PRIVATE -fno-sanitize=all -static -pthread)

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
  if(FIXEL_TESTS)
    add_test(NAME driver.gud_dummy_hcd
             COMMAND fixel-gud-qemu-test $<TARGET_FILE:fixel-ffs-gud-device> $<TARGET_FILE:fixel-gud-vm-host>
                     ${CMAKE_BINARY_DIR}/gud-qemu)
    set_tests_properties(driver.gud_dummy_hcd PROPERTIES LABELS driver SKIP_RETURN_CODE 77 TIMEOUT 240)
  endif()
endif()
