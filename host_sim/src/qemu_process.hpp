// Runs one QEMU guest (qemu-system-arm / -riscv32), or another emulator's command, for the
// QEMU tests and for fixel-sim estimate: starts it in a private temp directory (with a QMP socket
// if asked, and the given input files, which semihosting SYS_OPEN finds there),
// collects its console output (semihosting text goes
// to QEMU's stderr, merged with stdout here), waits for marker lines, takes
// screendumps through QMP, and always kills QEMU and removes the temp
// directory when the object goes away (also if the test itself is killed:
// the child gets PR_SET_PDEATHSIG). Host only.
#pragma once
#include <string>
#include <sys/types.h>
#include <utility>
#include <vector>

namespace fixel::qemu {

struct Options {
  std::string qemu;                // path of qemu-system-arm
  std::string machine;             // -M
  std::string kernel;              // -kernel ELF
  std::vector<std::string> extra;  // more arguments (-m 64, -icount shift=0, ...)
  bool qmp = false;                // open a QMP socket (needed for screendump)
  double timeout_s = 30;           // hard limit for the whole run
  // Files written into the temp directory (QEMU's working directory) before it starts:
  // name -> contents, for the guest to read through semihosting.
  std::vector<std::pair<std::string, std::string>> files;
  // When not empty: run this program and its arguments instead of QEMU (qemu, machine,
  // kernel, extra and qmp unused), with the same temp directory, files, output and timeout
  // (fixel-sim estimate's rp2040js run: node estimate.mjs).
  std::vector<std::string> command;
};

class Process {
 public:
  explicit Process(const Options& opt);
  ~Process();
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  // Waits until a console line starting with `prefix` has arrived (returns it)
  // or the guest exits / the deadline passes (returns false).
  bool wait_for_line(const std::string& prefix, std::string* line);
  // Waits for QEMU to exit; returns its exit status, or -1 on timeout or when
  // it died from a signal. Kills QEMU on timeout.
  int wait_exit();
  // QMP screendump into `path` (PPM). False with a message on error.
  bool screendump(const std::string& path, std::string* error);
  // Asks QEMU to quit (QMP) and reaps it; kills it if it does not go.
  void quit();

  const std::string& output() const { return out_; }
  const std::string& tempdir() const { return dir_; }
  double seconds_left() const;
  pid_t pid() const { return pid_; }

 private:
  bool pump(double max_wait_s);  // reads output; false once QEMU closed it
  bool qmp_connect(std::string* error);
  bool qmp_command(const std::string& json, std::string* reply, std::string* error);
  void kill_now();

  Options opt_;
  std::string dir_;
  std::string out_;
  size_t scanned_ = 0;
  pid_t pid_ = -1;
  int out_fd_ = -1;
  int qmp_fd_ = -1;
  std::string qmp_buf_;
  int status_ = -2;  // -2 running, else exit status or -1
  double deadline_ = 0;
};

}  // namespace fixel::qemu
