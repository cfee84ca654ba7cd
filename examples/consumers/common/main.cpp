// The host consumers' program (every examples/consumers/* project builds this file):
// renders fixel_cube.hpp's frame with the core, prints the result line, and exits 0
// only when the frame passed its own checks (fixel_cube::Result::ok).
#include <stdio.h>

#include "fixel_cube.hpp"

int main() {
  alignas(8) static unsigned char arena[8192];
  const fixel_cube::Result r = fixel_cube::render_cube(arena, sizeof arena);
  char line[160];
  if (fixel_cube::format_result(r, line, sizeof line) == 0) return 2;
  fputs(line, stdout);
  return r.ok ? 0 : 1;
}
