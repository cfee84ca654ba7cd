// See qemu_process.hpp.
#include "src/qemu_process.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <stdexcept>
#include <thread>
#include <unistd.h>

namespace fixel::qemu {
namespace {
double now_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}
}  // namespace

Process::Process(const Options& opt) : opt_(opt) {
  deadline_ = now_s() + opt.timeout_s;
  char tmpl[] = "/tmp/fixel-qemu-XXXXXX";
  if (mkdtemp(tmpl) == nullptr) throw std::runtime_error("mkdtemp failed");
  dir_ = tmpl;
  if (opt.command.empty()) opt_.kernel = std::filesystem::absolute(opt.kernel).string();  // QEMU runs in dir_
  for (const auto& [name, bytes] : opt.files) {
    std::ofstream f(dir_ + "/" + name, std::ios::binary);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!f) throw std::runtime_error("cannot write " + dir_ + "/" + name);
  }

  std::vector<std::string> args = {opt.qemu, "-M", opt.machine, "-display", "none", "-monitor", "none",
                                   "-serial", "none", "-nodefaults", "-semihosting-config",
                                   "enable=on,target=native", "-kernel", opt_.kernel};
  if (opt.qmp) {
    args.push_back("-qmp");
    args.push_back("unix:" + dir_ + "/qmp.sock,server=on,wait=off");
  }
  args.insert(args.end(), opt.extra.begin(), opt.extra.end());
  if (!opt.command.empty()) args = opt.command;

  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  const pid_t parent = getpid();
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    dup2(fds[1], 1);
    dup2(fds[1], 2);
    close(fds[0]);
    close(fds[1]);
    setenv("QEMU_AUDIO_DRV", "none", 1);  // versatilepb has a sound chip; keep ALSA quiet
    if (chdir(dir_.c_str()) != 0) _exit(127);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(fds[1]);
  out_fd_ = fds[0];
  fcntl(out_fd_, F_SETFL, O_NONBLOCK);
}

Process::~Process() {
  kill_now();
  if (out_fd_ >= 0) close(out_fd_);
  if (qmp_fd_ >= 0) close(qmp_fd_);
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

double Process::seconds_left() const { return deadline_ - now_s(); }

void Process::kill_now() {
  if (pid_ > 0 && status_ == -2) {
    ::kill(pid_, SIGKILL);
    int st = 0;
    waitpid(pid_, &st, 0);
    status_ = -1;
  }
}

bool Process::pump(double max_wait_s) {
  if (out_fd_ < 0) return false;
  pollfd p{out_fd_, POLLIN, 0};
  const int ms = static_cast<int>(std::max(0.0, max_wait_s) * 1000);
  if (poll(&p, 1, ms) <= 0) return true;
  char buf[65536];
  for (;;) {
    const ssize_t n = read(out_fd_, buf, sizeof buf);
    if (n > 0) {
      out_.append(buf, static_cast<size_t>(n));
      continue;
    }
    if (n == 0) {
      close(out_fd_);
      out_fd_ = -1;
      return false;
    }
    return errno == EAGAIN || errno == EINTR;
  }
}

bool Process::wait_for_line(const std::string& prefix, std::string* line) {
  for (;;) {
    // Scan complete lines not yet looked at.
    size_t nl;
    while ((nl = out_.find('\n', scanned_)) != std::string::npos) {
      const std::string l = out_.substr(scanned_, nl - scanned_);
      scanned_ = nl + 1;
      if (l.compare(0, prefix.size(), prefix) == 0) {
        if (line) *line = l;
        return true;
      }
    }
    if (seconds_left() <= 0) return false;
    if (!pump(std::min(0.2, seconds_left()))) {
      // Output closed: QEMU is gone; a last partial line cannot match.
      return false;
    }
  }
}

int Process::wait_exit() {
  while (status_ == -2) {
    while (pump(std::min(0.1, std::max(0.0, seconds_left())))) {
      int st = 0;
      if (waitpid(pid_, &st, WNOHANG) == pid_) {
        status_ = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
        break;
      }
      if (seconds_left() <= 0) break;
    }
    if (status_ != -2) break;
    if (seconds_left() <= 0) {
      kill_now();
      return -1;
    }
    int st = 0;
    // Output closed: reap (bounded by the deadline).
    while (waitpid(pid_, &st, WNOHANG) == 0) {
      if (seconds_left() <= 0) {
        kill_now();
        return -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    status_ = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  }
  // Collect what is still in the pipe (bounded: QEMU is gone, so it ends).
  for (int i = 0; i < 1000 && pump(0); ++i) {
  }
  return status_;
}

bool Process::qmp_connect(std::string* error) {
  if (qmp_fd_ >= 0) return true;
  const std::string path = dir_ + "/qmp.sock";
  while (seconds_left() > 0) {
    const int fd = socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::strncpy(a.sun_path, path.c_str(), sizeof a.sun_path - 1);
    if (connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) {
      qmp_fd_ = fd;
      std::string reply;
      // Greeting, then capabilities negotiation.
      if (!qmp_command("", &reply, error)) return false;
      return qmp_command(R"({"execute":"qmp_capabilities"})", &reply, error);
    }
    close(fd);
    pump(0.05);
  }
  *error = "could not connect to QEMU's QMP socket";
  return false;
}

// Sends `json` (unless empty) and returns the first reply line that is not an
// asynchronous event.
bool Process::qmp_command(const std::string& json, std::string* reply, std::string* error) {
  if (!json.empty()) {
    const std::string msg = json + "\n";
    if (write(qmp_fd_, msg.data(), msg.size()) != static_cast<ssize_t>(msg.size())) {
      *error = "QMP write failed";
      return false;
    }
  }
  for (;;) {
    size_t nl;
    while ((nl = qmp_buf_.find('\n')) != std::string::npos) {
      std::string l = qmp_buf_.substr(0, nl);
      qmp_buf_.erase(0, nl + 1);
      if (l.find("\"event\"") != std::string::npos) continue;
      if (l.find("\"error\"") != std::string::npos) {
        *error = "QMP error: " + l;
        return false;
      }
      *reply = l;
      return true;
    }
    if (seconds_left() <= 0) {
      *error = "timeout waiting for QMP";
      return false;
    }
    pollfd p{qmp_fd_, POLLIN, 0};
    pump(0);
    if (poll(&p, 1, 100) > 0) {
      char buf[4096];
      const ssize_t n = read(qmp_fd_, buf, sizeof buf);
      if (n <= 0) {
        *error = "QMP connection closed";
        return false;
      }
      qmp_buf_.append(buf, static_cast<size_t>(n));
    }
  }
}

bool Process::screendump(const std::string& path, std::string* error) {
  if (!qmp_connect(error)) return false;
  std::string reply;
  std::string json = R"({"execute":"screendump","arguments":{"filename":")" + path + "\"}}";
  return qmp_command(json, &reply, error);
}

void Process::quit() {
  std::string err, reply;
  if (status_ == -2 && qmp_fd_ >= 0) qmp_command(R"({"execute":"quit"})", &reply, &err);
  const double until = now_s() + 2.0;
  while (status_ == -2 && now_s() < until) {
    int st = 0;
    if (waitpid(pid_, &st, WNOHANG) == pid_) {
      status_ = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
      break;
    }
    pump(0.02);
  }
  kill_now();
}

}  // namespace fixel::qemu
