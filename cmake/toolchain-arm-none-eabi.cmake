# Toolchain file for bare-metal ARM with Debian's gcc-arm-none-eabi.
# Pick the core with -DFIXEL_ARM_CPU=cortex-m0|cortex-m0plus|cortex-m3|cortex-m4|
# cortex-m7|cortex-m33|arm926ej-s (the presets do), and the float ABI with
# -DFIXEL_ARM_FLOAT_ABI=soft|softfp|hard plus -DFIXEL_ARM_FPU=<-mfpu value>
# (default soft, no FPU: fixel's device path has no float). A hard-float
# firmware project needs a hard-float archive (the ABI tags must match to
# link), so the cortex-m4f/cortex-m7 presets build one; the core itself takes
# these flags from here and never sets its own.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_AR arm-none-eabi-ar)
set(CMAKE_OBJCOPY arm-none-eabi-objcopy)
set(CMAKE_SIZE arm-none-eabi-size)
set(CMAKE_NM arm-none-eabi-nm)
set(CMAKE_OBJDUMP arm-none-eabi-objdump)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

if(NOT FIXEL_ARM_CPU)
  set(FIXEL_ARM_CPU cortex-m0)
endif()
set(FIXEL_ARM_CPU "${FIXEL_ARM_CPU}" CACHE STRING "ARM core to build for")
if(NOT FIXEL_ARM_FLOAT_ABI)
  set(FIXEL_ARM_FLOAT_ABI soft)
endif()
set(FIXEL_ARM_FLOAT_ABI "${FIXEL_ARM_FLOAT_ABI}" CACHE STRING "ARM float ABI: soft, softfp or hard")
set(FIXEL_ARM_FPU "${FIXEL_ARM_FPU}" CACHE STRING "ARM -mfpu value (empty: the compiler's default)")
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES FIXEL_ARM_CPU FIXEL_ARM_FLOAT_ABI FIXEL_ARM_FPU)
if(NOT FIXEL_ARM_FLOAT_ABI MATCHES "^(soft|softfp|hard)$")
  message(FATAL_ERROR "FIXEL_ARM_FLOAT_ABI=${FIXEL_ARM_FLOAT_ABI}: expected soft, softfp or hard")
endif()

if(FIXEL_ARM_CPU STREQUAL "arm926ej-s")
  set(_fixel_arch "-mcpu=arm926ej-s -marm -mfloat-abi=${FIXEL_ARM_FLOAT_ABI}")
else()
  set(_fixel_arch "-mcpu=${FIXEL_ARM_CPU} -mthumb -mfloat-abi=${FIXEL_ARM_FLOAT_ABI}")
endif()
if(FIXEL_ARM_FPU)
  string(APPEND _fixel_arch " -mfpu=${FIXEL_ARM_FPU}")
endif()
set(CMAKE_C_FLAGS_INIT "${_fixel_arch} -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT "${_fixel_arch} -ffunction-sections -fdata-sections")
set(CMAKE_ASM_FLAGS_INIT "${_fixel_arch}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${_fixel_arch} -Wl,--gc-sections -nostartfiles")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
