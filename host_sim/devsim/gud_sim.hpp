// devsim/gud_sim.hpp - a GUD (generic USB display) device at the request level.
//
// Owns: the device side of the protocol, decoded from the wire bytes on its
// own (not with the host's encoder): the descriptor, formats, connector and
// modes it offers; the request order it requires (descriptor first; state
// check before commit; commit before buffers; every SET_BUFFER followed by
// bulk data of exactly its length before the next); the header fields it
// checks (rectangle inside the mode, length = width x height x bytes per
// pixel, no compression, within max_buffer_size); GET_STATUS after each SET;
// and the frame it assembles. A bogus descriptor can be configured for fault
// tests (raw bytes served as-is).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace fixel::devsim {

struct GudSimConfig {
  uint16_t width = 320, height = 240;
  std::vector<uint8_t> formats = {0x40, 0x80};  // RGB565, XRGB8888
  uint32_t flags = 1;                           // STATUS_ON_SET
  uint32_t max_buffer_size = 0;                 // 0 = no limit
  std::vector<uint8_t> raw_descriptor;          // when not empty, served instead of a valid one
  unsigned busy_replies = 0;                    // GET_STATUS says busy this many times per SET
};

class GudSim {
 public:
  explicit GudSim(GudSimConfig cfg);
  // Return bytes transferred, or -1 for a stalled request.
  int control_in(uint8_t request, uint16_t value, uint8_t* buf, uint16_t len);
  int control_out(uint8_t request, uint16_t value, const uint8_t* data, uint16_t len);
  int bulk_out(const uint8_t* p, size_t n);

  const std::vector<std::string>& errors() const { return errors_; }
  void clear_errors() { errors_.clear(); }
  bool enabled() const { return committed_ && controller_on_ && display_on_; }
  uint8_t format() const { return format_; }
  // The assembled frame, width x height pixels in the committed format (little-endian).
  const std::vector<uint8_t>& frame() const { return frame_; }
  uint64_t buffers_completed() const { return buffers_done_; }
  // Bulk bytes the pending SET_BUFFER still expects (0 when none is pending): a
  // real device (boards/usb/vm) reads exactly this many from its bulk endpoint.
  size_t bulk_expected() const { return pending_ ? blen_ - bulk_.size() : 0; }
  void unplug() { unplugged_ = true; }

 private:
  void error(const std::string& s) { if (errors_.size() < 64) errors_.push_back(s); }
  uint8_t set_status(uint8_t st) { status_ = st; busy_left_ = cfg_.busy_replies; return st; }
  GudSimConfig cfg_;
  std::vector<std::string> errors_;
  bool got_descriptor_ = false, checked_ = false, committed_ = false, controller_on_ = false, display_on_ = false;
  bool unplugged_ = false;
  uint8_t format_ = 0, status_ = 0;
  unsigned busy_left_ = 0;
  unsigned bpp_ = 0;
  std::vector<uint8_t> frame_;
  // Pending buffer.
  bool pending_ = false;
  uint32_t bx_ = 0, by_ = 0, bw_ = 0, bh_ = 0, blen_ = 0;
  std::vector<uint8_t> bulk_;
  uint64_t buffers_done_ = 0;
};

}  // namespace fixel::devsim
