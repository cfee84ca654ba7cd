#include "common/qemu_vm.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;

namespace fixel::boards::qemu_vm {

namespace {
long long now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
std::string module_key(std::string n) {
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}
// The comma-separated `depends=` of a module's .modinfo section.
std::vector<std::string> module_depends(const fs::path& ko) {
  const std::string s = slurp(ko);
  std::vector<std::string> out;
  const std::string key = std::string(1, '\0') + "depends=";
  const size_t at = s.find(key);
  if (at == std::string::npos) return out;
  const size_t b = at + key.size(), e = s.find('\0', b);
  std::stringstream list(s.substr(b, e - b));
  for (std::string d; std::getline(list, d, ',');)
    if (!d.empty()) out.push_back(module_key(d));
  return out;
}
bool is_vmlinuz(const fs::path& p, const Arch& a) {
  const std::string n = p.filename().string(), tail = "-" + a.deb;
  return n.rfind("vmlinuz-6.1.0-", 0) == 0 && n.size() > tail.size() && n.compare(n.size() - tail.size(), tail.size(), tail) == 0;
}
std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

// The options that make apt-get / apt-cache work on `a`'s packages: none for
// the native architecture; else a private configuration under `cache`/apt
// (sources, lists, archives, no dpkg status, no lock), updated once, or
// again when `refresh` (a cached list may name a version the mirror dropped).
bool apt_options(const Arch& a, const fs::path& cache, bool refresh, std::string* opts, std::string* why) {
  opts->clear();
  if (native(a)) return true;
  const fs::path apt = fs::absolute(cache) / "apt";
  *opts = " -o APT::Architecture=" + a.deb + " -o APT::Architectures=" + a.deb +
          " -o Dir::Etc::SourceList=" + quoted(apt / "sources.list") + " -o Dir::Etc::SourceParts=" +
          quoted(apt / "sources.list.d") + " -o Dir::State::Lists=" + quoted(apt / "lists") +
          " -o Dir::Cache=" + quoted(apt / "cache") +
          " -o Dir::State::status=/dev/null -o Debug::NoLocking=1 -o APT::Sandbox::User=root"
          " -o Acquire::Retries=1 -o Acquire::http::Timeout=20";
  const std::string key = "deb [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] ";
  std::string sources;
  for (const char* suite : {"bookworm", "bookworm-updates", "bookworm-backports"})
    sources += key + "http://deb.debian.org/debian " + suite + " main\n";
  sources += key + "http://deb.debian.org/debian-security bookworm-security main\n";
  if (!refresh && slurp(apt / "updated") == sources) return true;  // lists fetched for these sources
  for (const char* d : {"lists/partial", "cache/archives/partial", "sources.list.d"}) fs::create_directories(apt / d);
  std::ofstream(apt / "sources.list") << sources;
  int rc = 0;
  const std::string out = run("apt-get" + *opts + " update", &rc);
  if (rc != 0) { *why = "apt-get update for " + a.deb + " failed: " + out.substr(0, 300); return false; }
  std::ofstream(apt / "updated") << sources;
  return true;
}
}  // namespace

const Arch& amd64() {
  static const Arch a{"amd64", "qemu-system-x86_64", "ttyS0", {}, "qemu-system-x86"};
  return a;
}
const Arch& arm64() {
  static const Arch a{"arm64", "qemu-system-aarch64", "ttyAMA0", {"-M", "virt", "-cpu", "cortex-a57"}, "qemu-system-arm"};
  return a;
}
bool native(const Arch& a) {
  int rc = 0;
  std::string out = run("dpkg --print-architecture", &rc);
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return rc == 0 && out == a.deb;
}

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
bool statically_linked(const fs::path& p) {
  int rc = 0;
  return run("file -L '" + p.string() + "'", &rc).find("statically linked") != std::string::npos;
}
std::string static_busybox() {
  for (const char* b : {"/bin/busybox", "/usr/bin/busybox"})
    if (fs::exists(b) && statically_linked(b)) return b;
  return "";
}
std::string missing_tools(const Arch& arch) {
  if (!have(arch.qemu.c_str())) return arch.qemu + " not installed (apt-get install " + arch.qemu_package + ")";
  if (!have("cpio")) return "cpio not installed";
  if (!have("apt-get") || !have("dpkg-deb")) return "apt-get and dpkg-deb are needed to fetch the kernel";
  // A foreign architecture's busybox is fetched with packages().
  if (native(arch) && static_busybox().empty()) return "a static busybox is needed (apt-get install busybox-static)";
  return "";
}

bool packages(const fs::path& cache, const std::vector<std::string>& names, const fs::path& root, std::string* why,
              const Arch& arch) {
  std::string list;
  for (const auto& n : names) list += " " + n;
  const fs::path stamp = root / ".fixel-packages";
  if (fs::exists(stamp) && slurp(stamp) == list) return true;
  std::string opts, dl;
  const fs::path debs = cache / "debs";
  fs::remove_all(root);
  int rc = 1;
  for (int attempt = 0; attempt < 2 && rc != 0; ++attempt) {  // the second with fresh lists
    if (!apt_options(arch, cache, attempt > 0, &opts, why)) return false;
    fs::remove_all(debs);
    fs::create_directories(debs);
    dl = run("cd " + quoted(debs) + " && apt-get" + opts + " download" + list, &rc);
    if (native(arch)) break;  // the system's lists are not ours to refresh
  }
  if (rc != 0) { *why = "apt-get download" + list + " (" + arch.deb + ") failed: " + dl.substr(0, 400); return false; }
  for (const auto& e : fs::directory_iterator(debs)) {
    const std::string out = run("dpkg-deb -x " + quoted(e.path()) + " " + quoted(root), &rc);
    if (rc != 0) { *why = "dpkg-deb -x " + e.path().filename().string() + ": " + out.substr(0, 200); return false; }
  }
  fs::remove_all(debs);
  std::ofstream(stamp) << list;
  return true;
}

// Cache layout: <cache>/vmlinuz-6.1.0-N-<arch>, <cache>/modules/<file>.ko and
// <cache>/modules/<name>.load (the files to insmod for <name>, in order).
bool kernel(const fs::path& cache, const std::vector<std::string>& modules, Kernel* k, std::string* why,
            const Arch& arch) {
  fs::create_directories(cache / "modules");
  const auto cached = [&] {
    k->vmlinuz.clear();
    k->modules.clear();
    for (const auto& e : fs::directory_iterator(cache))
      if (is_vmlinuz(e.path(), arch)) k->vmlinuz = e.path().string();
    if (k->vmlinuz.empty()) return false;
    for (const auto& m : modules) {
      const fs::path load = cache / "modules" / (module_key(m) + ".load");
      if (!fs::exists(load)) return false;
      std::stringstream files(slurp(load));
      for (std::string f; std::getline(files, f);) {
        const fs::path p = cache / "modules" / f;
        if (!fs::exists(p)) return false;
        if (std::find(k->modules.begin(), k->modules.end(), p) == k->modules.end()) k->modules.push_back(p);
      }
    }
    return true;
  };
  if (cached()) return true;
  int rc = 1;
  std::string opts, pkg, dl;
  const std::string meta = "linux-image-" + arch.deb;
  for (int attempt = 0; attempt < 2 && rc != 0; ++attempt) {  // the second with fresh lists
    if (!apt_options(arch, cache, attempt > 0, &opts, why)) return false;
    const std::string deps = run("apt-cache" + opts + " depends " + meta, &rc);
    const auto at = deps.find("linux-image-6.1.0-");
    if (rc != 0 || at == std::string::npos) { *why = "apt-cache does not know " + meta; return false; }
    pkg = deps.substr(at, deps.find_first_of(" \n", at) - at);
    dl = run("cd " + quoted(cache) + " && apt-get" + opts + " download " + pkg, &rc);
    if (native(arch)) break;  // the system's lists are not ours to refresh
  }
  if (rc != 0) { *why = "apt-get download " + pkg + " failed: " + dl.substr(0, 300); return false; }
  const fs::path root = cache / "root";
  for (const auto& e : fs::directory_iterator(cache)) {
    if (e.path().extension() == ".deb") {
      run("dpkg-deb -x '" + e.path().string() + "' '" + root.string() + "'", &rc);
      if (rc != 0) { *why = "dpkg-deb -x failed"; return false; }
      fs::remove(e.path());
    }
  }
  // Keep only the kernel image and the requested modules (the package's modules are ~400 MB).
  std::map<std::string, fs::path> ko;
  std::string found;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (is_vmlinuz(e.path(), arch)) found = e.path().string();
    if (e.path().extension() == ".ko") ko[module_key(e.path().stem().string())] = e.path();
  }
  if (found.empty()) { *why = "no vmlinuz in " + pkg; return false; }
  fs::copy_file(found, cache / fs::path(found).filename(), fs::copy_options::overwrite_existing);
  for (const auto& m : modules) {
    std::vector<std::string> order;
    std::set<std::string> seen;
    bool missing = false;
    // Depth first: a module's dependencies before it.
    std::function<void(const std::string&)> visit = [&](const std::string& n) {
      if (!seen.insert(n).second) return;
      const auto it = ko.find(n);
      if (it == ko.end()) { *why = "module " + n + " (for " + m + ") is not in " + pkg; missing = true; return; }
      for (const auto& d : module_depends(it->second)) visit(d);
      order.push_back(it->second.filename().string());
      fs::copy_file(it->second, cache / "modules" / it->second.filename(), fs::copy_options::overwrite_existing);
    };
    visit(module_key(m));
    if (missing) { fs::remove_all(root); return false; }
    std::ofstream load(cache / "modules" / (module_key(m) + ".load"));
    for (const auto& f : order) load << f << "\n";
  }
  fs::remove_all(root);
  if (!cached()) { *why = "kernel cache in " + cache.string() + " incomplete after extraction"; return false; }
  return true;
}

bool initramfs(const fs::path& root, const std::string& busybox,
               const std::vector<std::pair<fs::path, std::string>>& files, const std::vector<std::string>& applets,
               const std::string& init_script, const fs::path& out, std::string* why) {
  fs::remove_all(root);
  for (const char* d : {"bin", "dev", "proc", "sys", "tmp"}) fs::create_directories(root / d);
  fs::copy_file(busybox, root / "bin/busybox");
  for (const auto& a : applets) fs::create_symlink("busybox", root / "bin" / a);
  for (const auto& [src, dst] : files) {
    const fs::path to = root / fs::path(dst).relative_path();
    fs::create_directories(to.parent_path());
    std::error_code ec;
    fs::copy_file(src, to, fs::copy_options::overwrite_existing, ec);
    if (ec) { *why = "copy " + src.string() + ": " + ec.message(); return false; }
  }
  std::ofstream(root / "init") << init_script;
  fs::permissions(root / "init", fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);
  int rc = 0;
  run("cd '" + root.string() + "' && find . | cpio -o -H newc > '" + fs::absolute(out).string() + "'", &rc);
  if (rc != 0) { *why = "cpio failed"; return false; }
  return true;
}

bool shared_libraries(const fs::path& program, std::vector<std::pair<fs::path, std::string>>* files,
                      std::string* why) {
  int rc = 0;
  const std::string out = run("ldd '" + program.string() + "'", &rc);
  if (rc != 0) { *why = "ldd " + program.string() + ": " + out.substr(0, 200); return false; }
  std::stringstream lines(out);
  for (std::string l; std::getline(lines, l);) {
    // "libx.so.1 => /lib/.../libx.so.1 (0x...)" or "/lib64/ld-linux-x86-64.so.2 (0x...)"
    const size_t slash = l.find('/');
    if (slash == std::string::npos) continue;
    const std::string path = l.substr(slash, l.find(' ', slash) - slash);
    files->emplace_back(fs::canonical(path), path);
  }
  return true;
}

Vm::Vm(const fs::path& work, const std::string& vmlinuz, const fs::path& initrd, const std::string& append,
       const std::vector<std::string>& extra, const Arch& arch)
    : serial_(work / "serial.log"), sock_((work / "monitor.sock").string()) {
  fs::remove(serial_);
  fs::remove(sock_);
  t0_ns_ = now_ns();
  std::vector<std::string> args = {arch.qemu};
  args.insert(args.end(), arch.machine.begin(), arch.machine.end());
  const std::vector<std::string> common = {"-m", "256", "-display", "none", "-no-reboot",
                                           "-kernel", vmlinuz, "-initrd", initrd.string(), "-append", append,
                                           "-serial", "file:" + serial_.string(),
                                           "-monitor", "unix:" + sock_ + ",server=on,wait=off"};
  args.insert(args.end(), common.begin(), common.end());
  args.insert(args.end(), extra.begin(), extra.end());
  pid_ = fork();
  if (pid_ == 0) {
    setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // no qemu left running when the test is killed (a CTest timeout)
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    _exit(127);
  }
}

double Vm::seconds() const { return static_cast<double>(now_ns() - t0_ns_) / 1e9; }

std::string Vm::wait_for(const std::vector<std::string>& markers, int timeout_s) {
  const long long t0 = now_ns();
  for (;;) {
    log_ = slurp(serial_);
    for (const auto& m : markers)
      if (log_.find(m) != std::string::npos) return m;
    if (pid_ <= 0) return "";
    int st = 0;
    if (::waitpid(pid_, &st, WNOHANG) == pid_) { pid_ = -1; log_ = slurp(serial_); return ""; }
    if (now_ns() - t0 > static_cast<long long>(timeout_s) * 1000000000LL) return "";
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
}

bool Vm::monitor(const std::string& cmd) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::snprintf(a.sun_path, sizeof a.sun_path, "%s", sock_.c_str());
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

void Vm::stop() {
  if (pid_ <= 0) return;
  ::kill(-pid_, SIGKILL);
  ::kill(pid_, SIGKILL);
  ::waitpid(pid_, nullptr, 0);
  pid_ = -1;
}

}  // namespace fixel::boards::qemu_vm
