#include "fixel/version.hpp"

#include <cstring>

#include "fixel_catch.hpp"

TEST_CASE("version string is semantic major.minor.patch") {
  const char* v = fixel::version_string();
  REQUIRE(v != nullptr);
  int dots = 0;
  for (const char* p = v; *p; ++p) dots += (*p == '.');
  CHECK(dots == 2);
}
