// The cube of examples/consumers/common/fixel_cube.hpp rendered on a Cortex-M4F, hard
// float, with the installed fixel::core; the result line goes out over semihosting and
// the exit status is the frame's own check (0 = ok). The packaging test compares the
// line with the host's render of the same header: the frames must be bit-identical.
#include "fixel_cube.hpp"
#include "semihost.hpp"

#if !defined(__ARM_FP)
#error "this example is the hard-float one: build with -mfpu=fpv4-sp-d16 -mfloat-abi=hard"
#endif

namespace {
alignas(8) unsigned char g_arena[8192];
}  // namespace

int main() {
  const fixel_cube::Result r = fixel_cube::render_cube(g_arena, sizeof g_arena);
  char line[160];
  const size_t n = fixel_cube::format_result(r, line, sizeof line);
  if (n == 0) return 2;
  fw::semihost::write(line, n);
  return r.ok ? 0 : 1;
}
