# Toolchain file for bare-metal RV32IMC (no FPU: the ESP32-C3 / CH32V class) with Debian's
# gcc-riscv64-unknown-elf and picolibc-riscv64-unknown-elf. The multilib GCC builds 32-bit
# code with -march/-mabi; picolibc ships no rv32imc library, and GCC picks its rv32im/ilp32
# one (checked with -print-multi-directory: compressed and uncompressed code link together).
# Everything is soft-float (ilp32): fixel's device path has no float.
#
# Debian ships no libstdc++ for this target, so core/'s two standard headers (<limits>,
# <type_traits>) come from firmware/riscv/cxx/, a minimal freestanding subset.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR riscv32)
set(CMAKE_C_COMPILER riscv64-unknown-elf-gcc)
set(CMAKE_CXX_COMPILER riscv64-unknown-elf-g++)
set(CMAKE_ASM_COMPILER riscv64-unknown-elf-gcc)
set(CMAKE_AR riscv64-unknown-elf-ar)
set(CMAKE_OBJCOPY riscv64-unknown-elf-objcopy)
set(CMAKE_SIZE riscv64-unknown-elf-size)
set(CMAKE_NM riscv64-unknown-elf-nm)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

if(NOT FIXEL_RISCV_ARCH)
  set(FIXEL_RISCV_ARCH rv32imc)
endif()
set(FIXEL_RISCV_ARCH "${FIXEL_RISCV_ARCH}" CACHE STRING "RISC-V -march to build for (ilp32, no F/D)")
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES FIXEL_RISCV_ARCH)

get_filename_component(_fixel_cxx_shim "${CMAKE_CURRENT_LIST_DIR}/../firmware/riscv/cxx" ABSOLUTE)
# -misa-spec=2.2: "i" includes the CSR instructions (Zicsr) that the startup, trap and
# instret code need, as on every RV32IMC MCU. Since ISA 20191213 (GCC 12's default) Zicsr is
# its own extension, but -march=rv32imc_zicsr would miss GCC 12's multilib table and link the
# rv64 default libraries; with 2.2 it picks rv32im/ilp32. The generated code is the same.
set(_fixel_arch "-march=${FIXEL_RISCV_ARCH} -misa-spec=2.2 -mabi=ilp32 --specs=picolibc.specs")
set(CMAKE_C_FLAGS_INIT "${_fixel_arch} -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT "${_fixel_arch} -isystem ${_fixel_cxx_shim} -ffunction-sections -fdata-sections")
set(CMAKE_ASM_FLAGS_INIT "${_fixel_arch}")
# The link line repeats the compile flags (and so the specs: given twice, GCC refuses them).
set(CMAKE_EXE_LINKER_FLAGS_INIT "-Wl,--gc-sections -nostartfiles")

# Link C++ with the C driver: g++ would add -lstdc++, which does not exist here, and nothing
# of fixel's needs it (no exceptions, RTTI or heap; the runtime defines __cxa_pure_virtual).
set(CMAKE_CXX_LINK_EXECUTABLE
    "<CMAKE_C_COMPILER> <FLAGS> <CMAKE_CXX_LINK_FLAGS> <LINK_FLAGS> <OBJECTS> -o <TARGET> <LINK_LIBRARIES>")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
