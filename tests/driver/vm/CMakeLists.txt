# driver.spidev_qemu: the spidev transport against Debian's arm64 kernel under
# qemu-system-aarch64 (spi-gpio on the PL061, a spidev child), its wire
# decoded from qemu's PL061 trace and checked with the DCS panel simulator
# (qemu_spidev_test.cpp). Not a Catch2 test: it exits 77 (not run) when a tool
# or package is missing.
add_executable(fixel-spidev-qemu-test qemu_spidev_test.cpp)
target_compile_options(fixel-spidev-qemu-test PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel-spidev-qemu-test PRIVATE fixel_board_arm64_vm fixel_board_spidev fixel::fixel_devsim fixel::core)
add_test(NAME driver.spidev_qemu
         COMMAND fixel-spidev-qemu-test ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/arm64-qemu/cache
                 ${CMAKE_BINARY_DIR}/arm64-qemu/spidev)
set_tests_properties(driver.spidev_qemu PROPERTIES LABELS driver SKIP_RETURN_CODE 77 TIMEOUT 240
                     RESOURCE_LOCK arm64_qemu_cache)
