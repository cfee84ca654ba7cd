// See semihost.hpp. The trap differs by core: BKPT 0xAB on M-profile (Thumb),
// SVC 0x123456 in ARM state on the ARM926, and on RISC-V an EBREAK between two marker
// instructions (the RISC-V semihosting spec: op in a0, argument in a1, result in a0).
#include "semihost.hpp"

namespace fw::semihost {
namespace {
constexpr uint32_t kSysOpen = 0x01;
constexpr uint32_t kSysClose = 0x02;
constexpr uint32_t kSysWrite = 0x05;
constexpr uint32_t kSysRead = 0x06;
constexpr uint32_t kSysFlen = 0x0C;
constexpr uint32_t kSysExitExtended = 0x20;
constexpr uint32_t kAdpStoppedApplicationExit = 0x20026;

uint32_t g_console = 0xFFFFFFFFu;  // semihosting handle of ":tt" for writing

size_t zlen(const char* s) {
  size_t n = 0;
  while (s[n] != 0) ++n;
  return n;
}

uint32_t console() {
  if (g_console == 0xFFFFFFFFu) {
    static const char kTt[] = ":tt";
    // mode 4 = "w": QEMU maps ":tt" opened for writing to its console.
    const uint32_t args[3] = {reinterpret_cast<uint32_t>(kTt), 4u, 3u};
    g_console = call(kSysOpen, args);
  }
  return g_console;
}
}  // namespace

uint32_t call(uint32_t op, const void* arg) {
#if defined(__riscv)
  register uint32_t a0 __asm__("a0") = op;
  register const void* a1 __asm__("a1") = arg;
  // The three instructions must be uncompressed and on one page (QEMU reads the neighbours
  // of the EBREAK): norvc, and 16-byte alignment keeps the 12 bytes inside a page.
  __asm__ volatile(
      ".option push\n.option norvc\n.balign 16\n"
      "slli zero, zero, 0x1f\nebreak\nsrai zero, zero, 7\n.option pop"
      : "+r"(a0)
      : "r"(a1)
      : "memory");
  return a0;
#else
  register uint32_t r0 __asm__("r0") = op;
  register const void* r1 __asm__("r1") = arg;
#if defined(__ARM_ARCH_PROFILE) && __ARM_ARCH_PROFILE == 'M'
  __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
#else
  __asm__ volatile("svc 0x123456" : "+r"(r0) : "r"(r1) : "memory");
#endif
  return r0;
#endif
}

void write(const char* s, size_t len) {
  if (len == 0) return;
  const uint32_t args[3] = {console(), reinterpret_cast<uint32_t>(s), static_cast<uint32_t>(len)};
  call(kSysWrite, args);
}

void write(const char* zstring) { write(zstring, zlen(zstring)); }

void write_dec(uint32_t v) {
  char buf[10];
  int n = 0;
  do {
    buf[9 - n] = static_cast<char>('0' + v % 10u);
    v /= 10u;
    ++n;
  } while (v != 0);
  write(buf + 10 - n, static_cast<size_t>(n));
}

void write_field(const char* name, uint32_t v) {
  write(" ");
  write(name);
  write("=");
  write_dec(v);
}

void write_hex(uint32_t v, int digits) {
  static const char kHex[] = "0123456789abcdef";
  char buf[8];
  if (digits > 8) digits = 8;
  for (int i = 0; i < digits; ++i) buf[digits - 1 - i] = kHex[(v >> (4 * i)) & 0xFu];
  write(buf, static_cast<size_t>(digits));
}

int32_t open_read(const char* path) {
  // mode 1 = "rb".
  const uint32_t args[3] = {reinterpret_cast<uint32_t>(path), 1u, static_cast<uint32_t>(zlen(path))};
  return static_cast<int32_t>(call(kSysOpen, args));
}

int32_t file_length(int32_t handle) {
  const uint32_t args[1] = {static_cast<uint32_t>(handle)};
  return static_cast<int32_t>(call(kSysFlen, args));
}

bool read(int32_t handle, void* buf, size_t len) {
  const uint32_t args[3] = {static_cast<uint32_t>(handle), reinterpret_cast<uint32_t>(buf),
                            static_cast<uint32_t>(len)};
  return call(kSysRead, args) == 0;  // the number of bytes NOT read
}

void close(int32_t handle) {
  const uint32_t args[1] = {static_cast<uint32_t>(handle)};
  call(kSysClose, args);
}

void exit(int status) {
  const uint32_t args[2] = {kAdpStoppedApplicationExit, static_cast<uint32_t>(status)};
  for (;;) call(kSysExitExtended, args);
}

}  // namespace fw::semihost
