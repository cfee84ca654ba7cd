#include "fixel/version.hpp"

#include <cstring>

#include "fixel_catch.hpp"

TEST_CASE("version string is semantic major.minor.patch") {
  const char* v = fixel::version_string();
  REQUIRE(v != nullptr);
  int dots = 0;
  for (const char* p = v; *p; ++p) dots += (*p == '.');
  CHECK(dots == 2);
  // The CMake project's version (and so fixelConfigVersion.cmake and fixel-core.pc).
  CHECK(std::strcmp(v, FIXEL_PROJECT_VERSION) == 0);
}
