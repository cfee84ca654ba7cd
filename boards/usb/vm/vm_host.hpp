// boards/usb/vm/vm_host.hpp - what the host sides of the real-kernel USB
// tests share (fixel-gud-vm-host, fixel-ft232h-vm-host; inside the VM).
//
// Owns: their console conventions: "<tag>-ERROR <why>", the byte comparison
// of the device's frame with the memory render ("<tag>-COMPARE <differing
// bytes> <first differing byte or -1> <fnv1a64 of the render>"), and one
// fault case's outcome for driver.usb_faults_dummy_hcd:
//   FIXEL-USB-FAULT <case> ms=<ms>; stage=<open|init|frame|none>; status=<BusStatus>; <error text>
// plus waiting for a file the device writes (the frame and its count).
#pragma once
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "fixel/display/bus.hpp"
#include "usb/vm/frame_hash.hpp"

namespace fixel::boards::vm {

inline int host_error(const char* tag, const std::string& why) {
  std::printf("%s-ERROR %s\n", tag, why.c_str());
  std::fflush(stdout);
  return 1;
}

// The host programs' command line: <frame-file> [--then-unplugged | --fault <case>].
enum class HostMode { compare, then_unplugged, fault, bad };
inline HostMode host_mode(int argc, char** argv) {
  if (argc == 2) return HostMode::compare;
  if (argc == 3 && std::string(argv[2]) == "--then-unplugged") return HostMode::then_unplugged;
  if (argc == 4 && std::string(argv[2]) == "--fault") return HostMode::fault;
  return HostMode::bad;
}

inline std::string slurp(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// Waits up to `ms` for file `p` to hold exactly `want`.
inline bool wait_for_content(const std::string& p, const std::string& want, int ms) {
  for (int i = 0; i < ms / 100 && slurp(p) != want; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  return slurp(p) == want;
}

inline long long ms_since(std::chrono::steady_clock::time_point t0) {
  return static_cast<long long>(
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0).count());
}

// The gadget enumerates a moment after the UDC is bound: `attempt` (an open
// or init returning a BusStatus) is repeated while the device is absent, up to 10 s.
template <class F>
display::BusStatus when_enumerated(F attempt) {
  display::BusStatus st = display::BusStatus::absent;
  for (int i = 0; i < 100; ++i) {
    st = attempt();
    if (st != display::BusStatus::absent && st != display::BusStatus::disconnected) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return st;
}

// Prints the COMPARE line; returns the number of differing bytes (a size mismatch counts every byte).
inline size_t compare_frame(const char* tag, const std::string& got, const std::vector<uint8_t>& want) {
  size_t bad = 0;
  long long first = -1;
  if (got.size() != want.size()) {
    bad = want.size();
    first = 0;
  } else {
    for (size_t i = 0; i < want.size(); ++i) {
      if (static_cast<uint8_t>(got[i]) != want[i] && bad++ == 0) first = static_cast<long long>(i);
    }
  }
  std::printf("%s-COMPARE %zu %lld %016llx\n", tag, bad, first,
              static_cast<unsigned long long>(fnv1a64(want.data(), want.size())));
  std::fflush(stdout);
  return bad;
}

// After a frame: waits for <file>.count to read `count` (the device's count
// of what this side sent, `what`), then compares <file> with `want`. 0 when
// identical, else 1 (an ERROR line says so when the device never got there).
inline int check_device_frame(const char* tag, const std::string& file, uint64_t count, const char* what,
                              const std::vector<uint8_t>& want) {
  const std::string host_tag = std::string(tag) + "-HOST";
  if (!wait_for_content(file + ".count", std::to_string(count) + "\n", 5000))
    return host_error(host_tag.c_str(), std::string("the device did not take ") + std::to_string(count) + " " + what +
                                            " (it reports '" + slurp(file + ".count") + "')");
  return compare_frame(tag, slurp(file), want) == 0 ? 0 : 1;
}

inline void report_fault(const std::string& name, long long ms, const char* stage, display::BusStatus st,
                         const std::string& text) {
  std::printf("FIXEL-USB-FAULT %s ms=%lld; stage=%s; status=%s; %s\n", name.c_str(), ms, stage,
              display::bus_status_name(st), text.c_str());
  std::fflush(stdout);
}

}  // namespace fixel::boards::vm
