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
#include <fcntl.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "fbdev/fb_scene.hpp"
#include "fixel/framebuffer.hpp"
#include "fixel/pixel_format.hpp"

namespace fs = std::filesystem;
using namespace fixel;

namespace {

constexpr int kSkip = 77;

int skip(const std::string& why) {
  std::printf("SKIPPED: %s\n", why.c_str());
  return kSkip;
}
int fail(const std::string& why) {
  std::printf("FAILED: %s\n", why.c_str());
  return 1;
}
std::string run(const std::string& cmd, int* rc) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) { *rc = -1; return out; }
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  *rc = pclose(p);
  return out;
}
bool have(const char* prog) {
  int rc = 0;
  run(std::string("command -v ") + prog, &rc);
  return rc == 0;
}
std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// Finds or fetches vmlinuz of linux-image-6.1.0-*-amd64 into `cache`.
std::string kernel(const fs::path& cache, std::string* why) {
  fs::create_directories(cache);
  for (const auto& e : fs::recursive_directory_iterator(cache))
    if (e.path().filename().string().rfind("vmlinuz-6.1.0-", 0) == 0) return e.path().string();
  int rc = 0;
  const std::string deps = run("apt-cache depends linux-image-amd64", &rc);
  const auto at = deps.find("linux-image-6.1.0-");
  if (rc != 0 || at == std::string::npos) { *why = "apt-cache does not know linux-image-amd64"; return ""; }
  const std::string pkg = deps.substr(at, deps.find_first_of(" \n", at) - at);
  const std::string dl = run("cd '" + cache.string() + "' && apt-get download " + pkg, &rc);
  if (rc != 0) { *why = "apt-get download " + pkg + " failed: " + dl.substr(0, 300); return ""; }
  for (const auto& e : fs::directory_iterator(cache)) {
    if (e.path().extension() == ".deb") {
      run("dpkg-deb -x '" + e.path().string() + "' '" + (cache / "root").string() + "'", &rc);
      if (rc != 0) { *why = "dpkg-deb -x failed"; return ""; }
      fs::remove(e.path());  // keep only the extracted kernel
    }
  }
  // Keep only the kernel image (the package's modules are ~400 MB).
  std::string found;
  for (const auto& e : fs::recursive_directory_iterator(cache / "root"))
    if (e.path().filename().string().rfind("vmlinuz-6.1.0-", 0) == 0) found = e.path().filename().string();
  if (found.empty()) { *why = "no vmlinuz in " + pkg; return ""; }
  fs::copy_file(cache / "root" / "boot" / found, cache / found, fs::copy_options::overwrite_existing);
  fs::remove_all(cache / "root");
  return (cache / found).string();
}

bool monitor(const std::string& sock, const std::string& cmd) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::snprintf(a.sun_path, sizeof a.sun_path, "%s", sock.c_str());
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) { ::close(fd); return false; }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // banner
  const std::string line = cmd + "\n";
  const bool ok = ::write(fd, line.data(), line.size()) == static_cast<ssize_t>(line.size());
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  char buf[1024];
  ::fcntl(fd, F_SETFL, O_NONBLOCK);
  while (::read(fd, buf, sizeof buf) > 0) {}
  ::close(fd);
  return ok;
}

// The host's render of the scene fixel-fbdev-demo draws: the same call, into memory.
bool expected_frame(std::vector<uint8_t>* out, RenderStats* st) {
  return boards::fbscene::render_to_memory(PixelFormat::rgb565_le, out, st);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) return fail("usage: fixel-fbdev-qemu-test <demo-binary> <work-dir>");
  const fs::path demo = argv[1], work = argv[2];
  if (!have("qemu-system-x86_64")) return skip("qemu-system-x86_64 not installed (apt-get install qemu-system-x86)");
  if (!have("cpio")) return skip("cpio not installed");
  std::string busybox;
  for (const char* b : {"/bin/busybox", "/usr/bin/busybox"}) if (fs::exists(b)) busybox = b;
  int rc = 0;
  if (busybox.empty() || run("file -L " + busybox, &rc).find("statically linked") == std::string::npos)
    return skip("a static busybox is needed (apt-get install busybox-static)");
  if (run("file -L '" + demo.string() + "'", &rc).find("statically linked") == std::string::npos)
    return skip("fixel-fbdev-demo is not statically linked (sanitizer builds cannot link it static)");
  std::string why;
  const std::string vmlinuz = kernel(work / "kernel", &why);
  if (vmlinuz.empty()) return skip("no Debian kernel: " + why);

  // Initramfs: busybox, the demo, and an init that runs it.
  const fs::path root = work / "initramfs";
  fs::remove_all(root);
  for (const char* d : {"bin", "dev", "proc", "sys"}) fs::create_directories(root / d);
  fs::copy_file(busybox, root / "bin/busybox");
  fs::copy_file(demo, root / "fixel-fbdev-demo");
  for (const char* l : {"sh", "mount", "sleep", "cat"}) fs::create_symlink("busybox", root / "bin" / l);
  {
    std::ofstream init(root / "init");
    init << "#!/bin/sh\nmount -t devtmpfs dev /dev\nmount -t proc proc /proc\nmount -t sysfs sys /sys\n"
            "/fixel-fbdev-demo /dev/fb0 > /dev/ttyS0 2>&1\necho FIXEL-INIT-END > /dev/ttyS0\nwhile true; do sleep 60; done\n";
  }
  fs::permissions(root / "init", fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);
  const fs::path initrd = work / "initrd.cpio";
  run("cd '" + root.string() + "' && find . | cpio -o -H newc > '" + initrd.string() + "'", &rc);
  if (rc != 0) return fail("cpio failed");

  const fs::path serial = work / "serial.log", dump = work / "screen.ppm";
  const std::string sock = (work / "monitor.sock").string();
  fs::remove(serial);
  fs::remove(dump);
  fs::remove(sock);
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    const std::string ser = "file:" + serial.string(), mon = "unix:" + sock + ",server=on,wait=off";
    execlp("qemu-system-x86_64", "qemu-system-x86_64", "-m", "256", "-display", "none", "-vga", "std", "-no-reboot",
           "-kernel", vmlinuz.c_str(), "-initrd", initrd.c_str(), "-append",
           "console=ttyS0 vga=0x314 panic=-1 quiet", "-serial", ser.c_str(), "-monitor", mon.c_str(),
           static_cast<char*>(nullptr));
    _exit(127);
  }
  auto stop = [&] {
    ::kill(-pid, SIGKILL);
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
  };
  // Wait for the demo (software emulation boots in about 10 s).
  std::string log;
  const auto t0 = std::chrono::steady_clock::now();
  while (log.find("FIXEL-FB-DONE") == std::string::npos && log.find("FIXEL-FB-ERROR") == std::string::npos &&
         log.find("FIXEL-INIT-END") == std::string::npos) {
    if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(120)) { stop(); return fail("guest did not finish in 120 s; serial log:\n" + log.substr(log.size() > 2000 ? log.size() - 2000 : 0)); }
    int st = 0;
    if (::waitpid(pid, &st, WNOHANG) == pid) return fail("qemu exited early; serial log:\n" + log);
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    log = slurp(serial);
  }
  const auto done = log.find("FIXEL-FB-DONE");
  if (done == std::string::npos) { stop(); return fail("guest reported: " + log.substr(log.find("FIXEL-"), 300)); }
  unsigned w = 0, h = 0, bpp = 0, stride = 0, covered = 0, drawn = 0;
  std::sscanf(log.c_str() + done, "FIXEL-FB-DONE %u %u %u %u %u %u", &w, &h, &bpp, &stride, &covered, &drawn);
  std::printf("guest /dev/fb0: %ux%u, %u bpp, stride %u; the guest's render covered %u pixels with %u triangles "
              "(%.1f s after boot started)\n",
              w, h, bpp, stride, covered, drawn,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  if (!monitor(sock, "screendump " + dump.string())) { stop(); return fail("cannot talk to the QEMU monitor"); }
  for (int i = 0; i < 40 && (!fs::exists(dump) || fs::file_size(dump) < 15); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  monitor(sock, "quit");
  stop();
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
