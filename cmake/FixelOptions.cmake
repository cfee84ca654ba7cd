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

# Only the core and its install rules: no host_sim, boards, tests, fuzzers or firmware, and
# none of their dependencies (libpng, nlohmann-json, tinyobjloader, CLI11, Catch2). The
# default when fixel is not the top-level project (FetchContent, add_subdirectory).
if(PROJECT_IS_TOP_LEVEL)
  set(_fixel_core_only_default OFF)
else()
  set(_fixel_core_only_default ON)
endif()
option(FIXEL_CORE_ONLY "Configure only fixel::core (no host or firmware parts)" ${_fixel_core_only_default})

include(FixelCoreFlags)

if(FIXEL_SANITIZE AND NOT CMAKE_CROSSCOMPILING)
  # -fno-sanitize=vptr: core/ is built with -fno-rtti, so its polymorphic
  # classes (LineSink, Panel, Bus) have no typeinfo for UBSan's vptr check.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-sanitize=vptr -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
