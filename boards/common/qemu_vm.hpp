// boards/common/qemu_vm.hpp - what the real-kernel tests share.
//
// Owns: the test verdicts (exit 0 / 1 / 77 = "not run", CTest's
// SKIP_RETURN_CODE), the guest architectures (amd64 under qemu-system-x86_64,
// arm64 under qemu-system-aarch64 -M virt), the tool checks (qemu, cpio, a
// static busybox), Debian's linux-image-6.1.0-*-<arch> fetched with `apt-get
// download` and cached in the build tree (vmlinuz and, on request, a few
// modules with their dependencies in load order, read from each module's
// .modinfo `depends=`), other packages of a foreign architecture fetched the
// same way (a private apt configuration in the cache: the system's apt and
// dpkg are not touched), the busybox initramfs, and one qemu run with its
// serial console in a file and its monitor on a socket.
// Used by boards/fbdev/qemu_fbdev_test.cpp, boards/usb/vm/qemu_gud_test.cpp
// and boards/spidev-gpiod/vm/qemu_gpiod_test.cpp.
#pragma once
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace fixel::boards::qemu_vm {

constexpr int kSkip = 77;
int skip(const std::string& why);  // prints "SKIPPED: why", returns kSkip
int fail(const std::string& why);  // prints "FAILED: why", returns 1

std::string run(const std::string& cmd, int* rc);  // shell command, stdout+stderr
bool have(const char* prog);
std::string slurp(const std::filesystem::path& p);
bool statically_linked(const std::filesystem::path& p);
// Empty when there is no tool problem, else why the test cannot run (a skip).

// A guest architecture: Debian's name for it, the qemu that runs it and how.
struct Arch {
  std::string deb;                    // "amd64", "arm64": the kernel is linux-image-<deb>
  std::string qemu;                   // "qemu-system-x86_64"
  std::string console;                // the serial console's tty ("ttyS0")
  std::vector<std::string> machine;   // qemu arguments before the common ones
  std::string qemu_package;           // what provides `qemu`, for the skip message
};
const Arch& amd64();
const Arch& arm64();  // -M virt, Cortex-A57: PL011 console, PL061 GPIO
// True when `a` is the architecture this machine's dpkg installs.
bool native(const Arch& a);

std::string missing_tools(const Arch& arch = amd64());
std::string static_busybox();  // its path, empty when none

struct Kernel {
  std::string vmlinuz;
  std::vector<std::filesystem::path> modules;  // dependencies first
};
// Finds or fetches the kernel into `cache`; `modules` are module names
// ("dummy_hcd"), '-' and '_' alike. False with *why set when unavailable.
bool kernel(const std::filesystem::path& cache, const std::vector<std::string>& modules, Kernel* k,
            std::string* why, const Arch& arch = amd64());

// `apt-get download`s `packages` ("name" or "name/suite") of `arch` into
// `cache` and extracts them all into `root` (cached: done once, a stamp file
// remembers the list). For a foreign architecture apt reads a private
// configuration under `cache` (sources: Debian 12, its updates, security and
// backports). False with *why set when a package cannot be had.
bool packages(const std::filesystem::path& cache, const std::vector<std::string>& packages,
              const std::filesystem::path& root, std::string* why, const Arch& arch = amd64());

// `root`/init is `init_script`; files are (source, path inside root); every
// listed busybox applet becomes a /bin symlink. Written to `out` (newc cpio).
bool initramfs(const std::filesystem::path& root, const std::string& busybox,
               const std::vector<std::pair<std::filesystem::path, std::string>>& files,
               const std::vector<std::string>& applets, const std::string& init_script,
               const std::filesystem::path& out, std::string* why);

// Copies what `ldd` lists for a dynamically linked program (libraries and
// the loader) as (source, same path) pairs for initramfs(). False if ldd fails.
bool shared_libraries(const std::filesystem::path& program,
                      std::vector<std::pair<std::filesystem::path, std::string>>* files, std::string* why);

class Vm {
 public:
  // Boots `vmlinuz` + `initrd` with `append` on `arch`'s qemu; extra qemu
  // arguments after the defaults (e.g. "-dtb", a file).
  Vm(const std::filesystem::path& work, const std::string& vmlinuz, const std::filesystem::path& initrd,
     const std::string& append, const std::vector<std::string>& extra, const Arch& arch = amd64());
  ~Vm() { stop(); }
  bool started() const { return pid_ > 0; }
  // Waits until the serial log holds one of `markers`; returns the marker
  // found, or "" on timeout or when qemu exits (log() has the console).
  std::string wait_for(const std::vector<std::string>& markers, int timeout_s);
  const std::string& log() const { return log_; }
  std::string log_tail(size_t n = 2000) const { return log_.substr(log_.size() > n ? log_.size() - n : 0); }
  double seconds() const;  // since the boot started
  bool monitor(const std::string& cmd);
  void stop();

 private:
  pid_t pid_ = -1;
  std::filesystem::path serial_;
  std::string sock_, log_;
  long long t0_ns_ = 0;
};

}  // namespace fixel::boards::qemu_vm
