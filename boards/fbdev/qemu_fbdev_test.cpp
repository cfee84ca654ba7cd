// fixel-fbdev-qemu-test: fbdev against a real kernel (CTest, label driver).
//
// Boots Debian's own kernel (linux-image-6.1.0-*-amd64, fetched with
// `apt-get download` into <build>/fbdev-qemu/ and cached there) under
// qemu-system-x86_64 with vga=0x314 (vesafb, 800x600, 16 bpp) and an
// initramfs of busybox-static plus fixel-fbdev-demo (static). The demo
// renders the demo scene (fb_scene.hpp: host_sim/scenes/default.json at
// 800x600) with the fixed-point core through FbPanel into /dev/fb0; this
// program takes the QEMU monitor's screendump and compares every pixel with
// its own render of the same scene (the same fbscene::render call, into a
// memory frame buffer), exactly: the 5/6/5 bits of each channel (the PPM's
// low bits are QEMU's expansion). Exit 0 = identical, 1 = different or
// broken, 77 = skipped (no qemu, busybox, cpio or kernel package): CTest
// reports SKIP_RETURN_CODE 77 as "not run", never as passed.
//   usage: fixel-fbdev-qemu-test <demo-binary> <work-dir>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "common/qemu_vm.hpp"
#include "fbdev/fb_scene.hpp"
#include "fixel/framebuffer.hpp"
#include "fixel/pixel_format.hpp"

namespace fs = std::filesystem;
using namespace fixel;
using namespace fixel::boards::qemu_vm;

namespace {

// The host's render of the scene fixel-fbdev-demo draws: the same call, into memory.
bool expected_frame(std::vector<uint8_t>* out, RenderStats* st) {
  return boards::fbscene::render_to_memory(PixelFormat::rgb565_le, out, st);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) return fail("usage: fixel-fbdev-qemu-test <demo-binary> <work-dir>");
  const fs::path demo = argv[1], work = argv[2];
  const std::string tools = missing_tools();
  if (!tools.empty()) return skip(tools);
  if (!statically_linked(demo))
    return skip("fixel-fbdev-demo is not statically linked (sanitizer builds cannot link it static)");
  std::string why;
  Kernel k;
  if (!kernel(work / "kernel", {}, &k, &why)) return skip("no Debian kernel: " + why);

  // Initramfs: busybox, the demo, and an init that runs it.
  const std::string init =
      "#!/bin/sh\nmount -t devtmpfs dev /dev\nmount -t proc proc /proc\nmount -t sysfs sys /sys\n"
      "/fixel-fbdev-demo /dev/fb0 > /dev/ttyS0 2>&1\necho FIXEL-INIT-END > /dev/ttyS0\nwhile true; do sleep 60; done\n";
  const fs::path initrd = work / "initrd.cpio";
  if (!initramfs(work / "initramfs", static_busybox(), {{demo, "/fixel-fbdev-demo"}}, {"sh", "mount", "sleep", "cat"},
                 init, initrd, &why))
    return fail(why);

  const fs::path dump = work / "screen.ppm";
  fs::remove(dump);
  Vm vm(work, k.vmlinuz, initrd, "console=ttyS0 vga=0x314 panic=-1 quiet", {"-vga", "std"});
  // Wait for the demo (software emulation boots in about 10 s).
  const std::string seen = vm.wait_for({"FIXEL-FB-DONE", "FIXEL-FB-ERROR", "FIXEL-INIT-END"}, 120);
  const std::string& log = vm.log();
  if (seen.empty()) return fail("guest did not finish in 120 s (or qemu exited); serial log:\n" + vm.log_tail());
  const auto done = log.find("FIXEL-FB-DONE");
  if (done == std::string::npos) return fail("guest reported: " + log.substr(log.find("FIXEL-"), 300));
  unsigned w = 0, h = 0, bpp = 0, stride = 0, covered = 0, drawn = 0;
  std::sscanf(log.c_str() + done, "FIXEL-FB-DONE %u %u %u %u %u %u", &w, &h, &bpp, &stride, &covered, &drawn);
  std::printf("guest /dev/fb0: %ux%u, %u bpp, stride %u; the guest's render covered %u pixels with %u triangles "
              "(%.1f s after boot started)\n",
              w, h, bpp, stride, covered, drawn, vm.seconds());
  if (!vm.monitor("screendump " + dump.string())) return fail("cannot talk to the QEMU monitor");
  for (int i = 0; i < 40 && (!fs::exists(dump) || fs::file_size(dump) < 15); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  vm.monitor("quit");
  vm.stop();
  if (w != 800 || h != 600 || bpp != 16 || stride != 1600) return fail("unexpected frame buffer geometry (expected 800x600x16, stride 1600)");

  // Compare.
  const std::string ppm = slurp(dump);
  unsigned pw = 0, ph = 0, maxv = 0;
  int off = 0;
  if (std::sscanf(ppm.c_str(), "P6 %u %u %u%n", &pw, &ph, &maxv, &off) != 3 || pw != w || ph != h || maxv != 255)
    return fail("screendump is not an 800x600 P6 PPM");
  const uint8_t* rgb = reinterpret_cast<const uint8_t*>(ppm.data()) + off + 1;
  if (ppm.size() < static_cast<size_t>(off + 1) + size_t(w) * h * 3) return fail("screendump truncated");
  std::vector<uint8_t> want;
  RenderStats st{};
  if (!expected_frame(&want, &st)) return fail("the host render of the demo scene failed");
  if (w != boards::fbscene::width() || h != boards::fbscene::height()) return fail("scene and screen sizes differ");
  std::printf("host render: %u pixels covered, %u triangles drawn, renderer RAM %u bytes\n",
              unsigned{st.pixels_covered}, unsigned{st.triangles_drawn}, unsigned{st.ram_bytes});
  if (st.pixels_covered != covered || st.triangles_drawn != drawn) return fail("guest and host render stats differ");
  if (st.pixels_covered < 10000) return fail("the scene covers almost nothing: not a useful comparison");
  size_t bad = 0, first = 0;
  std::string host_ppm = "P6 " + std::to_string(w) + " " + std::to_string(h) + " 255\n";
  for (size_t i = 0; i < size_t(w) * h; ++i) {
    const uint16_t v = static_cast<uint16_t>(want[2 * i] | (want[2 * i + 1] << 8));
    const unsigned r5 = v >> 11, g6 = (v >> 5) & 63, b5 = v & 31;
    const bool differs = (rgb[3 * i] >> 3) != r5 || (rgb[3 * i + 1] >> 2) != g6 || (rgb[3 * i + 2] >> 3) != b5;
    if (differs && bad++ == 0) first = i;
    for (unsigned c : {r5 << 3 | r5 >> 2, g6 << 2 | g6 >> 4, b5 << 3 | b5 >> 2}) host_ppm += static_cast<char>(c);
  }
  std::printf("%zu of %u pixels differ from the host frame\n", bad, w * h);
  if (bad != 0) {
    std::ofstream(work / "host.ppm", std::ios::binary) << host_ppm;  // next to screen.ppm, for a look
    std::printf("first at (%zu, %zu); the host frame is in %s\n", first % w, first / w, (work / "host.ppm").c_str());
  }
  return bad == 0 ? 0 : 1;
}
