// Gives fixel_test_main a source that uses the precompiled Catch2 header, so
// CMake builds the PCH that every test executable reuses (catch_main.cpp
// cannot: it must define CATCH_CONFIG_MAIN first).
#include "fixel_catch.hpp"
