# driver.spidev_qemu: the spidev transport against Debian's arm64 kernel under
# qemu-system-aarch64 (spi-gpio on the PL061, a spidev child), its wire
# decoded from qemu's PL061 trace and checked with the DCS panel simulator
# (qemu_spidev_test.cpp). Not a Catch2 test: it exits 77 (not run) when a tool
# or package is missing.
#
# The guest's sources come from the build, so that a moved file fails here and not silently
# in the guest: fixel's core is an aarch64 sub-build of core/ (its own CMakeLists, so its
# source list is the core target's; incremental, at build time), and the sources of
# fixel_board_spidev are the target's, written into spidev-guest-sources.txt with the guest's
# own main and the clock it uses. The test compiles those against Debian's arm64 libgpiod
# (fetched at test time) and links the core archive.
include(ExternalProject)
find_program(FIXEL_AARCH64_CXX aarch64-linux-gnu-g++)
set(_core_archive "")
if(FIXEL_AARCH64_CXX)
  set(_core_dir ${CMAKE_CURRENT_BINARY_DIR}/core-aarch64)
  set(_core_archive ${_core_dir}/libfixel_core.a)
  string(JOIN "|" _config ${FIXEL_CONFIG_DEFINES})
  ExternalProject_Add(fixel_core_aarch64
    SOURCE_DIR ${PROJECT_SOURCE_DIR}/core
    BINARY_DIR ${_core_dir}
    CMAKE_GENERATOR ${CMAKE_GENERATOR}
    CMAKE_ARGS
      -DCMAKE_CXX_COMPILER=${FIXEL_AARCH64_CXX}
      -DCMAKE_BUILD_TYPE=Release
      "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG"
      -DFIXEL_WERROR=${FIXEL_WERROR}
      "-DFIXEL_CONFIG_DEFINES=${_config}"
    LIST_SEPARATOR "|"
    BUILD_ALWAYS ON
    BUILD_BYPRODUCTS ${_core_archive}
    INSTALL_COMMAND "")
endif()

set(_guest_sources ${PROJECT_SOURCE_DIR}/boards/spidev-gpiod/vm/spidev_vm_guest.cpp
    ${PROJECT_SOURCE_DIR}/boards/common/clock.cpp)
get_target_property(_spidev_sources fixel_board_spidev SOURCES)
get_target_property(_spidev_dir fixel_board_spidev SOURCE_DIR)
foreach(s IN LISTS _spidev_sources)
  if(s MATCHES "\\.cpp$")
    get_filename_component(s ${s} ABSOLUTE BASE_DIR ${_spidev_dir})
    list(APPEND _guest_sources ${s})
  endif()
endforeach()
if(NOT FIXEL_WITH_GPIOD)  # the host build left the GPIO port out; the guest has libgpiod
  list(APPEND _guest_sources ${_spidev_dir}/gpiod_lines.cpp)
endif()
foreach(s IN LISTS _guest_sources)
  if(NOT EXISTS ${s})
    message(FATAL_ERROR "driver.spidev_qemu: guest source ${s} does not exist")
  endif()
endforeach()
list(REMOVE_DUPLICATES _guest_sources)
string(JOIN "\n" _lines ${_guest_sources} ${_core_archive})
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/spidev-guest-sources.txt CONTENT "${_lines}\n")

add_executable(fixel-spidev-qemu-test qemu_spidev_test.cpp)
target_compile_options(fixel-spidev-qemu-test PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel-spidev-qemu-test PRIVATE fixel_board_arm64_vm fixel_board_spidev fixel::fixel_devsim fixel::core)
if(TARGET fixel_core_aarch64)
  add_dependencies(fixel-spidev-qemu-test fixel_core_aarch64)
endif()
add_test(NAME driver.spidev_qemu
         COMMAND fixel-spidev-qemu-test ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/arm64-qemu/cache
                 ${CMAKE_BINARY_DIR}/arm64-qemu/spidev ${CMAKE_CURRENT_BINARY_DIR}/spidev-guest-sources.txt)
set_tests_properties(driver.spidev_qemu PROPERTIES LABELS driver SKIP_RETURN_CODE 77 TIMEOUT 240
                     RESOURCE_LOCK arm64_qemu_cache)
