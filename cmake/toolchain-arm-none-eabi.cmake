# Toolchain file for bare-metal ARM with Debian's gcc-arm-none-eabi.
# Pick the core with -DFIXEL_ARM_CPU=cortex-m0|cortex-m3|cortex-m4|arm926ej-s
# (the presets do). Everything is soft-float: fixel's device path has no float.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_AR arm-none-eabi-ar)
set(CMAKE_OBJCOPY arm-none-eabi-objcopy)
set(CMAKE_SIZE arm-none-eabi-size)
set(CMAKE_NM arm-none-eabi-nm)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

if(NOT FIXEL_ARM_CPU)
  set(FIXEL_ARM_CPU cortex-m0)
endif()
set(FIXEL_ARM_CPU "${FIXEL_ARM_CPU}" CACHE STRING "ARM core to build for")
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES FIXEL_ARM_CPU)

if(FIXEL_ARM_CPU STREQUAL "arm926ej-s")
  set(_fixel_arch "-mcpu=arm926ej-s -marm -mfloat-abi=soft")
else()
  set(_fixel_arch "-mcpu=${FIXEL_ARM_CPU} -mthumb -mfloat-abi=soft")
endif()
set(CMAKE_C_FLAGS_INIT "${_fixel_arch} -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT "${_fixel_arch} -ffunction-sections -fdata-sections")
set(CMAKE_ASM_FLAGS_INIT "${_fixel_arch}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${_fixel_arch} -Wl,--gc-sections -nostartfiles")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
