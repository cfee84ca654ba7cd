// Checks the quick start's picture: quickstart_picture QUICKSTART_EXE
// It must exit 0 and print a 240x240 binary PPM whose corner is the background (20, 20, 40),
// with the cube covering a plausible area in at least three flat face colours (three of its
// faces look at the camera), none of them the ambient-only floor.
#include <cstdio>
#include <cstring>
#include <set>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2) return std::fprintf(stderr, "usage: quickstart_picture QUICKSTART_EXE\n"), 2;
  FILE* p = popen(argv[1], "r");
  if (!p) return std::perror(argv[1]), 1;
  std::vector<unsigned char> out;
  unsigned char buf[65536];
  for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.insert(out.end(), buf, buf + n);
  const int rc = pclose(p);
  const char header[] = "P6 240 240 255\n";
  const size_t hlen = sizeof header - 1, w = 240, h = 240;
  auto fail = [](const std::string& why) { return std::fprintf(stderr, "quickstart: %s\n", why.c_str()), 1; };
  if (rc != 0) return fail("exited with status " + std::to_string(rc));
  if (out.size() != hlen + w * h * 3) return fail(std::to_string(out.size()) + " bytes, a 240x240 PPM has " + std::to_string(hlen + w * h * 3));
  if (std::memcmp(out.data(), header, hlen) != 0) return fail("not a 240x240 binary PPM header");
  const unsigned char* px = out.data() + hlen;
  const unsigned char bg[3] = {20, 20, 40};
  if (std::memcmp(px, bg, 3) != 0) return fail("the corner pixel is not the background (20, 20, 40)");
  std::set<unsigned> colours;
  size_t covered = 0;
  for (size_t i = 0; i < w * h; ++i) {
    const unsigned char* c = px + 3 * i;
    if (std::memcmp(c, bg, 3) == 0) continue;
    ++covered;
    colours.insert(unsigned(c[0]) << 16 | unsigned(c[1]) << 8 | c[2]);
  }
  if (covered < 4000 || covered > 20000) return fail(std::to_string(covered) + " pixels covered, expected 4000..20000");
  if (colours.size() != 3) return fail(std::to_string(colours.size()) + " colours on the cube, expected its 3 visible flat faces");
  // Ambient alone gives ka = (0.1, 0.05, 0.05) -> red 26; a lit face is brighter.
  for (unsigned c : colours)
    if ((c >> 16) <= 26) return fail("a face is no brighter than the ambient floor");
  std::printf("quickstart: %zu pixels covered in %zu face colours\n", covered, colours.size());
  return 0;
}
