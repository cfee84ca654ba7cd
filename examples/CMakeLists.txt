# The examples built by the host build itself and run by CTest (label examples):
#   quickstart/  the README's quick start: the core alone, a cube into a PPM on stdout
#   host/        an OBJ model turning over N frames into PNGs (core + host_sim's loaders)
# The others are projects of their own, as a user's would be, built by their tests:
#   consumers/, m4f-baremetal/  tests/packaging (add_subdirectory, FetchContent,
#                               find_package, pkg-config, a hard-float M4F image on QEMU)
#   pico/                       tests/rp2040 (Pico SDK build, run on rp2040js); its user code
#                               (pico/src) is held to 40 lines by examples.pico_user_code_lines
add_executable(fixel_quickstart quickstart/quickstart.cpp)
target_link_libraries(fixel_quickstart PRIVATE fixel::core)
target_compile_options(fixel_quickstart PRIVATE ${FIXEL_HOST_FLAGS} -Wconversion)

add_executable(fixel_rotate_obj host/rotate_obj.cpp)
target_link_libraries(fixel_rotate_obj PRIVATE fixel::core fixel::fixel_host)
target_compile_options(fixel_rotate_obj PRIVATE ${FIXEL_HOST_FLAGS})

set(_ex ${CMAKE_CURRENT_SOURCE_DIR})
set(_out ${CMAKE_CURRENT_BINARY_DIR}/out)
add_executable(fixel_quickstart_picture ${PROJECT_SOURCE_DIR}/tests/examples/quickstart_picture.cpp)
target_compile_options(fixel_quickstart_picture PRIVATE ${FIXEL_HOST_FLAGS})
add_test(NAME examples.quickstart
  COMMAND fixel_quickstart_picture $<TARGET_FILE:fixel_quickstart>)
add_test(NAME examples.readme_quickstart_is_the_file
  COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md -DFILE=${_ex}/quickstart/quickstart.cpp
          -P ${_ex}/check-readme-copy.cmake)
add_test(NAME examples.rotate_obj
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:fixel_rotate_obj>
          -DSCENE=${PROJECT_SOURCE_DIR}/host_sim/scenes/obj-model.json -DOUT=${_out}/rotate
          -P ${_ex}/check-rotate.cmake)
add_test(NAME examples.pico_user_code_lines
  COMMAND ${CMAKE_COMMAND} -DDIR=${_ex}/pico/src -DMAX=40 -P ${_ex}/check-pico-lines.cmake)
set_tests_properties(examples.quickstart examples.readme_quickstart_is_the_file examples.rotate_obj
                     examples.pico_user_code_lines
                     PROPERTIES LABELS examples TIMEOUT 120)
