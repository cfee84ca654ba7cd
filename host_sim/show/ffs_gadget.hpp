// ffs_gadget.hpp - what the FunctionFS device programs of the real-kernel USB
// tests share (fixel-ffs-gud-device, fixel-ffs-ft232h-device).
//
// Owns: the FunctionFS descriptor and string blobs for one vendor-class
// interface (full and high speed), opening a FunctionFS mount (ep0 written,
// the endpoint files opened), stalling a control request, the files the
// device leaves for the host side (written atomically; configfs attributes in
// place), and the faults a device can make through the stack:
//   unbind=<n>        unbind from the UDC after n bulk OUT bytes (the cable pulled)
//   halt=<n>          halt the bulk OUT endpoint after n bytes (the host sees a stall)
//   stop=<n>          stop reading bulk OUT after n bytes (the host times out)
//   stall-request=<r> stall every vendor control request r (decimal)
//   no-bulk-out       the interface has no bulk OUT endpoint
//   interrupt-out     the OUT endpoint is an interrupt endpoint, not bulk
#pragma once
#include <linux/usb/functionfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace fixel::ffs {

struct Endpoint {
  bool in;
  uint8_t type;  // USB_ENDPOINT_XFER_BULK, _INT
};

// FunctionFS descriptors (v2): one vendor-class interface with `eps`, max
// packet 64 at full and 512 at high speed. `flags` are extra FUNCTIONFS_* flags.
std::vector<uint8_t> descriptors(const std::vector<Endpoint>& eps, uint32_t flags);
std::vector<uint8_t> strings(const std::string& interface_name);

struct Fault {
  enum Kind { none, unbind, halt, stop, stall_request, no_bulk_out, interrupt_out } kind = none;
  uint64_t at = 0;  // bulk bytes, or the request number
  std::string udc_file;
};
// The device programs' command line: <functionfs-mount> <out-file> <ready-file>
// [<fault> <gadget-UDC-file>]; prints "<tag>-ERROR usage: <program> ..." and
// returns false when it is not that.
bool parse_args(int argc, char** argv, const char* tag, const char* program, const char* out_file, Fault* fault);
// Writes <ready-file> and prints "<tag>-READY"; false (an error printed) when it cannot.
bool announce_ready(const char* ready_file, const char* tag);

// Reads ep0's events until it fails, passing each to on_event(const usb_functionfs_event&).
template <class F>
void serve_events(int ep0, const char* tag, F on_event) {
  usb_functionfs_event ev[4];
  for (;;) {
    const ssize_t n = ::read(ep0, ev, sizeof ev);
    if (n < 0) {
      if (errno == EINTR) continue;
      std::printf("%s-ERROR ep0 read: %s\n", tag, std::strerror(errno));
      return;
    }
    for (size_t i = 0; i < static_cast<size_t>(n) / sizeof ev[0]; ++i) on_event(ev[i]);
  }
}

// Parses "<kind>[=<n>]"; false on an unknown kind.
bool parse_fault(const std::string& text, const std::string& udc_file, Fault* out);
// The endpoints (bulk OUT and, with `with_in`, bulk IN first) as the fault shapes them.
std::vector<Endpoint> endpoints_for(const Fault& f, bool with_in);

// Opens <mount>/ep0, writes the descriptors and strings and opens ep1..epN
// (N = eps.size()) read-write (so an OUT endpoint can be halted); prints
// "<tag>-ERROR ..." and returns false on failure.
bool open_function(const std::string& mount, const std::vector<uint8_t>& descs, const std::vector<uint8_t>& strs,
                   size_t n_eps, const char* tag, int* ep0, std::vector<int>* ep_fds);

// FunctionFS stalls a request when ep0 is used in the direction opposite to its data stage.
void stall(int ep0, bool in);
// Halts a bulk OUT endpoint: a write to its file (the wrong direction) does that.
void halt_out(int ep_fd);
// Makes an unbind, halt or stop fault happen once `bytes` bulk OUT bytes
// reached its threshold (once: the fault is then cleared), printing
// "<tag>-FAULT <kind> at <bytes> bulk bytes, <detail>". True for a stop: the
// caller stops reading `out_fd`.
bool bulk_fault(Fault& f, uint64_t bytes, int out_fd, const char* tag, const std::string& detail);
// Unbinds the gadget (writes an empty line to its configfs UDC file) from another thread.
void unbind_later(const std::string& udc_file, const char* tag);

bool write_file(const std::string& path, const void* p, size_t n);  // atomically (rename)
void note(const char* tag, const std::string& what);                // "<tag>-EVENT what", flushed

}  // namespace fixel::ffs
