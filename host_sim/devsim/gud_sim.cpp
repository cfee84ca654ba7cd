#include "devsim/gud_sim.hpp"

#include <cstring>

namespace fixel::devsim {

namespace {
uint32_t le32(const uint8_t* p) { return p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<uint32_t>(p[3]) << 24); }
uint16_t le16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }
void put32(std::vector<uint8_t>& v, uint32_t x) { for (int i = 0; i < 4; ++i) v.push_back(static_cast<uint8_t>(x >> (8 * i))); }
void put16(std::vector<uint8_t>& v, uint16_t x) { v.push_back(static_cast<uint8_t>(x)); v.push_back(static_cast<uint8_t>(x >> 8)); }
constexpr uint8_t ST_OK = 0, ST_BUSY = 1, ST_NOT_SUPPORTED = 2, ST_PROTOCOL = 3, ST_INVALID = 4;
}  // namespace

GudSim::GudSim(GudSimConfig cfg) : cfg_(std::move(cfg)) {}

int GudSim::control_in(uint8_t req, uint16_t value, uint8_t* buf, uint16_t len) {
  if (unplugged_) return -4;
  std::vector<uint8_t> r;
  if (req != 0x01 && !got_descriptor_) error("request " + std::to_string(req) + " before GET_DESCRIPTOR");
  switch (req) {
    case 0x00: {  // GET_STATUS
      uint8_t st = status_;
      if (busy_left_ > 0) { --busy_left_; st = ST_BUSY; }
      r.push_back(st);
      break;
    }
    case 0x01:  // GET_DESCRIPTOR
      got_descriptor_ = true;
      if (!cfg_.raw_descriptor.empty()) {
        r = cfg_.raw_descriptor;
      } else {
        put32(r, 0x1d50614d); r.push_back(1); put32(r, cfg_.flags); r.push_back(0); put32(r, cfg_.max_buffer_size);
        put32(r, cfg_.width); put32(r, cfg_.width); put32(r, cfg_.height); put32(r, cfg_.height);
      }
      break;
    case 0x40: r = cfg_.formats; break;                  // GET_FORMATS
    case 0x50: r = {0x02, 0, 0, 0, 0}; break;            // GET_CONNECTORS: one panel connector
    case 0x55: {                                          // GET_CONNECTOR_MODES
      if (value != 0) { error("modes of connector " + std::to_string(value) + ", only 0 exists"); return -1; }
      const uint16_t w = cfg_.width, h = cfg_.height;
      put32(r, 10000);
      for (uint16_t v : {w, uint16_t(w + 8), uint16_t(w + 16), uint16_t(w + 40), h, uint16_t(h + 2), uint16_t(h + 4), uint16_t(h + 10)}) put16(r, v);
      put32(r, 1u << 10);  // preferred
      break;
    }
    default:
      error("unsupported IN request " + std::to_string(req));
      return -1;
  }
  const size_t n = std::min<size_t>(r.size(), len);
  std::memcpy(buf, r.data(), n);
  return static_cast<int>(n);
}

int GudSim::control_out(uint8_t req, uint16_t, const uint8_t* d, uint16_t len) {
  if (unplugged_) return -4;
  if (!got_descriptor_) error("SET request " + std::to_string(req) + " before GET_DESCRIPTOR");
  switch (req) {
    case 0x61: {  // SET_STATE_CHECK: mode (24) + format + connector (+ 10-byte properties)
      checked_ = false;
      if (len < 26 || (len - 26) % 10 != 0) { error("SET_STATE_CHECK of " + std::to_string(len) + " bytes"); set_status(ST_PROTOCOL); return len; }
      const uint16_t hd = le16(d + 4), vd = le16(d + 12);
      const uint8_t fmt = d[24], conn = d[25];
      bool offered = false;
      for (uint8_t f : cfg_.formats) offered |= f == fmt;
      if (hd != cfg_.width || vd != cfg_.height || conn != 0 || !offered || (fmt != 0x40 && fmt != 0x80)) {
        error("SET_STATE_CHECK with mode " + std::to_string(hd) + "x" + std::to_string(vd) + ", format " +
              std::to_string(fmt) + ", connector " + std::to_string(conn) + " not offered");
        set_status(ST_INVALID);
        return len;
      }
      format_ = fmt;
      checked_ = true;
      set_status(ST_OK);
      return len;
    }
    case 0x62:  // SET_STATE_COMMIT
      if (!checked_) { error("SET_STATE_COMMIT without a successful SET_STATE_CHECK"); set_status(ST_PROTOCOL); return len; }
      committed_ = true;
      bpp_ = format_ == 0x80 ? 4 : 2;
      frame_.assign(static_cast<size_t>(cfg_.width) * cfg_.height * bpp_, 0);
      set_status(ST_OK);
      return len;
    case 0x63: case 0x64:
      if (len != 1) { error("enable request with " + std::to_string(len) + " bytes"); set_status(ST_PROTOCOL); return len; }
      (req == 0x63 ? controller_on_ : display_on_) = d[0] != 0;
      set_status(ST_OK);
      return len;
    case 0x60: {  // SET_BUFFER
      if (len != 25) { error("SET_BUFFER of " + std::to_string(len) + " bytes, expected 25"); set_status(ST_PROTOCOL); return len; }
      if (!committed_) { error("SET_BUFFER before SET_STATE_COMMIT"); set_status(ST_PROTOCOL); return len; }
      if (pending_) error("SET_BUFFER while " + std::to_string(bulk_.size()) + " of " + std::to_string(blen_) +
                          " bulk bytes of the previous buffer arrived; previous buffer dropped");
      pending_ = false;
      bulk_.clear();
      const uint32_t x = le32(d), y = le32(d + 4), w = le32(d + 8), h = le32(d + 12), length = le32(d + 16);
      const uint8_t comp = d[20];
      if (w == 0 || h == 0 || x + w > cfg_.width || y + h > cfg_.height) { error("SET_BUFFER rectangle outside the mode"); set_status(ST_INVALID); return len; }
      if (length != w * h * bpp_) { error("SET_BUFFER length " + std::to_string(length) + " != w*h*bpp " + std::to_string(w * h * bpp_)); set_status(ST_INVALID); return len; }
      if (comp != 0) { error("SET_BUFFER asks for compression the descriptor does not offer"); set_status(ST_INVALID); return len; }
      if (cfg_.max_buffer_size && length > cfg_.max_buffer_size) { error("SET_BUFFER larger than max_buffer_size"); set_status(ST_INVALID); return len; }
      if (!controller_on_ || !display_on_) error("SET_BUFFER before the controller and display are enabled");
      bx_ = x; by_ = y; bw_ = w; bh_ = h; blen_ = length;
      pending_ = true;
      set_status(ST_OK);
      return len;
    }
    default:
      error("unsupported OUT request " + std::to_string(req));
      set_status(ST_NOT_SUPPORTED);
      return -1;
  }
}

int GudSim::bulk_out(const uint8_t* p, size_t n) {
  if (unplugged_) return -4;
  if (!pending_) { error("bulk data without SET_BUFFER (" + std::to_string(n) + " bytes)"); return static_cast<int>(n); }
  bulk_.insert(bulk_.end(), p, p + n);
  if (bulk_.size() > blen_) { error("bulk data longer than SET_BUFFER announced"); pending_ = false; bulk_.clear(); return static_cast<int>(n); }
  if (bulk_.size() == blen_) {
    for (uint32_t r = 0; r < bh_; ++r) {
      std::memcpy(frame_.data() + ((by_ + r) * cfg_.width + bx_) * bpp_, bulk_.data() + r * bw_ * bpp_, bw_ * bpp_);
    }
    pending_ = false;
    bulk_.clear();
    ++buffers_done_;
  }
  return static_cast<int>(n);
}

}  // namespace fixel::devsim
