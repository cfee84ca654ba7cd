# User-facing switches. Every optional part can be turned off; a part whose
# dependency is missing turns itself off with a message (see FixelSummary).
option(FIXEL_TESTS "Build the Catch2 test suite" ON)
option(FIXEL_WITH_GPIOD "Linux spidev + libgpiod transport" ON)
option(FIXEL_WITH_LIBUSB "libusb-1.0 transports (FT232H, GUD)" ON)
option(FIXEL_FIRMWARE "Build the ARM firmware sub-builds (needs arm-none-eabi-gcc)" ON)
option(FIXEL_WITH_QEMU "Run firmware under qemu-system-arm in tests" ON)
option(FIXEL_WITH_FUZZ "Build libFuzzer targets (needs clang)" ON)
option(FIXEL_WITH_BENCH "Build Google Benchmark microbenchmarks" ON)
option(FIXEL_SANITIZE "Build host code with ASan + UBSan" OFF)

# Flags that every core/ translation unit gets, host or cross: freestanding
# C++17 with warnings as errors. core/ must not depend on exceptions, RTTI,
# the heap, stdio or libm; cmake/check-no-float.cmake enforces the symbol side.
set(FIXEL_CORE_FLAGS -Wall -Wextra -Wconversion -Wsign-conversion -Wshadow -Werror
    -fno-exceptions -fno-rtti -fno-threadsafe-statics)

# Host-side code (host_sim, boards, tests) may use the full standard library.
set(FIXEL_HOST_WARNINGS -Wall -Wextra -Wno-sign-compare)

if(FIXEL_SANITIZE AND NOT CMAKE_CROSSCOMPILING)
  # -fno-sanitize=vptr: core/ is built with -fno-rtti, so its polymorphic
  # classes (LineSink, Panel, Bus) have no typeinfo for UBSan's vptr check.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-sanitize=vptr -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
