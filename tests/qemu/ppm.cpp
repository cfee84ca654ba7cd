// See ppm.hpp. Header: "P6", width, height, maxval, separated by whitespace
// (with optional '#' comments), then exactly one whitespace byte and the data.
#include "ppm.hpp"

#include <cctype>
#include <fstream>
#include <iterator>

namespace fixel::qemu {
namespace {
bool next_int(const std::string& s, size_t* pos, int* v) {
  while (*pos < s.size()) {
    if (std::isspace(static_cast<unsigned char>(s[*pos]))) {
      ++*pos;
    } else if (s[*pos] == '#') {
      while (*pos < s.size() && s[*pos] != '\n') ++*pos;
    } else {
      break;
    }
  }
  if (*pos >= s.size() || !std::isdigit(static_cast<unsigned char>(s[*pos]))) return false;
  long x = 0;
  while (*pos < s.size() && std::isdigit(static_cast<unsigned char>(s[*pos]))) {
    x = x * 10 + (s[*pos] - '0');
    if (x > 100000) return false;
    ++*pos;
  }
  *v = static_cast<int>(x);
  return true;
}
}  // namespace

bool read_ppm(const std::string& path, RgbImage* img, std::string* error) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    *error = "cannot open " + path;
    return false;
  }
  std::string s((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (s.size() < 2 || s[0] != 'P' || s[1] != '6') {
    *error = path + ": not a binary PPM (P6)";
    return false;
  }
  size_t pos = 2;
  int w, h, maxval;
  if (!next_int(s, &pos, &w) || !next_int(s, &pos, &h) || !next_int(s, &pos, &maxval) || maxval != 255 ||
      w <= 0 || h <= 0) {
    *error = path + ": bad PPM header";
    return false;
  }
  ++pos;  // the single whitespace byte after maxval
  const size_t need = static_cast<size_t>(w) * static_cast<size_t>(h) * 3;
  if (s.size() - pos < need) {
    *error = path + ": PPM data truncated";
    return false;
  }
  img->width = w;
  img->height = h;
  img->rgb.assign(s.begin() + static_cast<std::ptrdiff_t>(pos), s.begin() + static_cast<std::ptrdiff_t>(pos + need));
  return true;
}

}  // namespace fixel::qemu
