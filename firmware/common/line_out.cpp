// See line_out.hpp. Lines are converted in chunks so the stack cost is small
// (the micro:bit has 16 KiB in all).
#include "line_out.hpp"

#include "semihost.hpp"

namespace fw {

void line_out(int y, const uint8_t* bytes, size_t n) {
  namespace sh = fw::semihost;
  static const char kHex[] = "0123456789abcdef";
  sh::write("FIXEL LINE ");
  sh::write_dec(static_cast<uint32_t>(y));
  sh::write(" ");
  char buf[128];
  size_t k = 0;
  for (size_t i = 0; i < n; ++i) {
    buf[k++] = kHex[bytes[i] >> 4];
    buf[k++] = kHex[bytes[i] & 15];
    if (k == sizeof buf) {
      sh::write(buf, k);
      k = 0;
    }
  }
  buf[k++] = '\n';
  sh::write(buf, k);
}

void frame_begin(const char* name, int width, int height, const char* format) {
  namespace sh = fw::semihost;
  sh::write("FIXEL FRAME ");
  sh::write(name);
  sh::write(" ");
  sh::write_dec(static_cast<uint32_t>(width));
  sh::write(" ");
  sh::write_dec(static_cast<uint32_t>(height));
  sh::write(" ");
  sh::write(format);
  sh::write("\n");
}

void frame_end(const char* name) {
  fw::semihost::write("FIXEL END ");
  fw::semihost::write(name);
  fw::semihost::write("\n");
}

}  // namespace fw
