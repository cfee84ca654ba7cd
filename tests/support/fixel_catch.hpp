// Includes Catch2 v2 (Debian 12) or v3, whichever the build found.
#pragma once
#if FIXEL_CATCH2_MAJOR >= 3
#include <catch2/catch_all.hpp>
#else
#include <catch2/catch.hpp>
#endif
