// Catch2 v2 needs one translation unit to define main(); v3 links Catch2WithMain.
#if FIXEL_CATCH2_MAJOR < 3
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
#endif
