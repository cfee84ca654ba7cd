# fixel_board_spidev: Linux spidev + GPIO lines for D/C, reset and backlight.
# The transport logic (spidev_bus) always builds and is tested through its
# seams; the Linux spidev port needs only kernel headers; the GPIO port needs
# libgpiod (v1 API in Debian 12's 1.6, v2 API where 2.x is found).
set(srcs spidev_bus.cpp linux_spidev.cpp)
if(FIXEL_WITH_GPIOD)
  list(APPEND srcs gpiod_lines.cpp)
endif()
add_library(fixel_board_spidev STATIC ${srcs})
target_include_directories(fixel_board_spidev PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_options(fixel_board_spidev PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel_board_spidev PUBLIC fixel::core fixel_board_common)
if(FIXEL_WITH_GPIOD)
  target_compile_definitions(fixel_board_spidev PUBLIC FIXEL_WITH_GPIOD=1 FIXEL_GPIOD_API=${FIXEL_GPIOD_API})
  target_link_libraries(fixel_board_spidev PRIVATE PkgConfig::GPIOD)
endif()
fixel_register_board_lib(fixel_board_spidev)

# driver.gpiod_v2: the libgpiod v2 path compiled, linked and run against a real
# libgpiod 2.x fetched from Debian into the build tree (gpiod-v2-check.cmake).
# Needs the v1 build's compile command (compile_commands.json) to start from.
if(FIXEL_WITH_GPIOD AND FIXEL_TESTS)
  add_test(NAME driver.gpiod_v2
           COMMAND ${CMAKE_COMMAND} -DBIN=${CMAKE_BINARY_DIR} -DSRC=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_BINARY_DIR}/gpiod-v2 -P ${CMAKE_CURRENT_SOURCE_DIR}/gpiod-v2-check.cmake)
  set_tests_properties(driver.gpiod_v2 PROPERTIES LABELS driver SKIP_REGULAR_EXPRESSION "SKIPPED:" TIMEOUT 240)
endif()

# driver.gpiod_qemu: gpiod_lines.cpp (v1 and v2) against a real kernel: Debian's
# arm64 kernel under qemu-system-aarch64 -M virt (PL061 GPIO); the guest is
# cross-built at test time with aarch64-linux-gnu-g++ against Debian's arm64
# libgpiod, fetched into the build tree (vm/arm64_guest.hpp).
# fixel_board_arm64_vm: that part shared with driver.spidev_qemu (tests/driver/vm/).
add_library(fixel_board_arm64_vm STATIC vm/arm64_guest.cpp vm/pl061_trace.cpp)
target_include_directories(fixel_board_arm64_vm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_options(fixel_board_arm64_vm PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel_board_arm64_vm PUBLIC fixel_board_common)
add_executable(fixel-gpiod-qemu-test vm/qemu_gpiod_test.cpp)
target_compile_options(fixel-gpiod-qemu-test PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel-gpiod-qemu-test PRIVATE fixel_board_arm64_vm)
if(FIXEL_TESTS)
  add_test(NAME driver.gpiod_qemu
           COMMAND fixel-gpiod-qemu-test ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/arm64-qemu/cache
                   ${CMAKE_BINARY_DIR}/arm64-qemu/gpiod)
  # The lock: driver.spidev_qemu fills the same kernel and package cache.
  set_tests_properties(driver.gpiod_qemu PROPERTIES LABELS driver SKIP_RETURN_CODE 77 TIMEOUT 240
                       RESOURCE_LOCK arm64_qemu_cache)
endif()
