# Locates the Raspberry Pi Pico SDK and includes its pico_sdk_init.cmake. Include this
# before project(). Looked for, in order: -DPICO_SDK_PATH=..., the PICO_SDK_PATH
# environment variable, then a checkout beside the fixel tree (../shared/pico-sdk from
# the repository root), which is where this project's CI keeps one. Nothing is
# downloaded: a missing SDK is a configure error that says where it looked.
set(_fixel_sdk_default "${CMAKE_CURRENT_LIST_DIR}/../../../shared/pico-sdk")
if(NOT PICO_SDK_PATH AND DEFINED ENV{PICO_SDK_PATH})
  set(PICO_SDK_PATH "$ENV{PICO_SDK_PATH}")
endif()
if(NOT PICO_SDK_PATH AND EXISTS "${_fixel_sdk_default}/pico_sdk_init.cmake")
  get_filename_component(PICO_SDK_PATH "${_fixel_sdk_default}" REALPATH)
endif()
if(NOT PICO_SDK_PATH OR NOT EXISTS "${PICO_SDK_PATH}/pico_sdk_init.cmake")
  message(FATAL_ERROR "Pico SDK not found (PICO_SDK_PATH='${PICO_SDK_PATH}'): pass "
          "-DPICO_SDK_PATH=<sdk> or set the PICO_SDK_PATH environment variable")
endif()
set(PICO_SDK_PATH "${PICO_SDK_PATH}" CACHE PATH "Raspberry Pi Pico SDK checkout" FORCE)
include("${PICO_SDK_PATH}/pico_sdk_init.cmake")
