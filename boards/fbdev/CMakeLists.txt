# fixel_board_fbdev: Linux frame buffer (/dev/fbN) as a fixel panel.
add_library(fixel_board_fbdev STATIC fb_panel.cpp fb_device.cpp)
target_include_directories(fixel_board_fbdev PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_options(fixel_board_fbdev PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel_board_fbdev PUBLIC fixel::core)
fixel_register_board_lib(fixel_board_fbdev)

# The real-kernel test (driver.fbdev_qemu): Debian's kernel under
# qemu-system-x86_64 boots an initramfs holding fixel-fbdev-demo, which renders
# the demo scene (fb_scene.hpp) into /dev/fb0; the host compares the
# screendump with its own render of the same scene.
#
# 1. The scene as constant core data: host_sim/scenes/default.json at the
#    vesafb mode's 800x600, converted by host_sim and written by fixel-scenegen
#    (the firmware's generator, defined by whichever part includes it first).
include(${PROJECT_SOURCE_DIR}/firmware/scenegen/tool.cmake)
set(_fb_gen ${CMAKE_BINARY_DIR}/generated/fbdev)
set(_fb_scene_json ${PROJECT_SOURCE_DIR}/host_sim/scenes/default.json)
add_custom_command(OUTPUT ${_fb_gen}/fb_scene_data.hpp
  COMMAND fixel-scenegen --scene ${_fb_scene_json} --width 800 --height 600 --format rgb565_le
          --name fbdev_default --out ${_fb_gen}/fb_scene_data.hpp
  DEPENDS fixel-scenegen ${_fb_scene_json}
  COMMENT "fixel-scenegen default.json (800x600 rgb565_le) -> fb_scene_data.hpp"
  VERBATIM)

# 2. The scene's render call, for host-side code (tests, the QEMU test's host side).
add_library(fixel_board_fbdev_scene STATIC fb_scene.cpp ${_fb_gen}/fb_scene_data.hpp)
target_include_directories(fixel_board_fbdev_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. PRIVATE ${_fb_gen})
target_compile_options(fixel_board_fbdev_scene PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel_board_fbdev_scene PUBLIC fixel::core)
fixel_register_board_lib(fixel_board_fbdev_scene)

# 3. The guest: statically linked, from sources (a static binary cannot carry
#    ASan, and fixel::core may be a sanitizer build), at -O2 so that the
#    800x600 frame renders in a few seconds under TCG.
file(GLOB_RECURSE _fb_core_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/src/*.cpp)
add_executable(fixel-fbdev-demo fbdev_demo.cpp fb_panel.cpp fb_device.cpp fb_scene.cpp
               ${_fb_gen}/fb_scene_data.hpp ${_fb_core_srcs})
target_include_directories(fixel-fbdev-demo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/.. ${_fb_gen}
                           ${PROJECT_SOURCE_DIR}/core/include)
target_compile_options(fixel-fbdev-demo PRIVATE ${FIXEL_HOST_FLAGS} -O2 -fno-sanitize=all)
target_link_options(fixel-fbdev-demo PRIVATE -fno-sanitize=all -static)

# 4. The host side: boots the guest, takes the screendump, compares.
add_executable(fixel-fbdev-qemu-test qemu_fbdev_test.cpp)
target_compile_options(fixel-fbdev-qemu-test PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel-fbdev-qemu-test PRIVATE fixel_board_fbdev_scene fixel_board_common fixel::core)
if(FIXEL_TESTS)
  add_test(NAME driver.fbdev_qemu
           COMMAND fixel-fbdev-qemu-test $<TARGET_FILE:fixel-fbdev-demo> ${CMAKE_BINARY_DIR}/fbdev-qemu)
  set_tests_properties(driver.fbdev_qemu PROPERTIES LABELS driver SKIP_RETURN_CODE 77 TIMEOUT 240)
endif()
