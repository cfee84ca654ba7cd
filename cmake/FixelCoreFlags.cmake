# The flags of every core/ (and firmware/) translation unit, host or cross: freestanding
# C++17 with the project's warning set. core/ must not depend on exceptions, RTTI, the
# heap, stdio or libm; cmake/check-no-float.cmake enforces the symbol side.
#
# Warnings become errors only with FIXEL_WERROR=ON (the presets and CI turn it on), so that
# a plain build with another compiler or optimisation level is not broken by a new warning.
# No architecture flags here: the core takes the CPU, FPU and float ABI of whoever builds
# it (the toolchain file, or the consumer's CMAKE_CXX_FLAGS).
option(FIXEL_WERROR "Treat compiler warnings as errors (the presets and CI turn it on)" OFF)
set(FIXEL_WERROR_FLAGS "")
if(FIXEL_WERROR)
  set(FIXEL_WERROR_FLAGS -Werror)
endif()
set(FIXEL_CORE_FLAGS -Wall -Wextra -Wconversion -Wsign-conversion -Wshadow ${FIXEL_WERROR_FLAGS}
    -fno-exceptions -fno-rtti -fno-threadsafe-statics)
