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
