#include "gud/gud_protocol.hpp"

#include <cstdio>

namespace fixel::gud {

namespace {
struct W {
  std::vector<uint8_t> b;
  void u8(uint8_t v) { b.push_back(v); }
  void u16(uint16_t v) { u8(static_cast<uint8_t>(v)); u8(static_cast<uint8_t>(v >> 8)); }
  void u32(uint32_t v) { u16(static_cast<uint16_t>(v)); u16(static_cast<uint16_t>(v >> 16)); }
};
struct R {
  const uint8_t* p;
  uint8_t u8() { return *p++; }
  uint16_t u16() { uint16_t v = static_cast<uint16_t>(p[0] | (p[1] << 8)); p += 2; return v; }
  uint32_t u32() { uint32_t v = u16(); return v | (static_cast<uint32_t>(u16()) << 16); }
};
void put_mode(W& w, const DisplayMode& m) {
  w.u32(m.clock);
  for (uint16_t v : {m.hdisplay, m.hsync_start, m.hsync_end, m.htotal, m.vdisplay, m.vsync_start, m.vsync_end, m.vtotal}) w.u16(v);
  w.u32(m.flags);
}
void get_mode(R& r, DisplayMode& m) {
  m.clock = r.u32();
  m.hdisplay = r.u16(); m.hsync_start = r.u16(); m.hsync_end = r.u16(); m.htotal = r.u16();
  m.vdisplay = r.u16(); m.vsync_start = r.u16(); m.vsync_end = r.u16(); m.vtotal = r.u16();
  m.flags = r.u32();
}
}  // namespace

std::vector<uint8_t> encode(const DisplayDescriptor& d) {
  W w;
  w.u32(d.magic); w.u8(d.version); w.u32(d.flags); w.u8(d.compression); w.u32(d.max_buffer_size);
  w.u32(d.min_width); w.u32(d.max_width); w.u32(d.min_height); w.u32(d.max_height);
  return w.b;
}
std::vector<uint8_t> encode(const DisplayMode& m) { W w; put_mode(w, m); return w.b; }
std::vector<uint8_t> encode(const Connector& c) { W w; w.u8(c.type); w.u32(c.flags); return w.b; }
std::vector<uint8_t> encode(const SetBuffer& b) {
  W w;
  w.u32(b.x); w.u32(b.y); w.u32(b.width); w.u32(b.height); w.u32(b.length); w.u8(b.compression); w.u32(b.compressed_length);
  return w.b;
}
std::vector<uint8_t> encode(const State& s) { W w; put_mode(w, s.mode); w.u8(s.format); w.u8(s.connector); return w.b; }

bool decode(const uint8_t* p, size_t n, DisplayDescriptor& d) {
  if (n < DisplayDescriptor::kSize) return false;
  R r{p};
  d.magic = r.u32(); d.version = r.u8(); d.flags = r.u32(); d.compression = r.u8(); d.max_buffer_size = r.u32();
  d.min_width = r.u32(); d.max_width = r.u32(); d.min_height = r.u32(); d.max_height = r.u32();
  return true;
}
bool decode(const uint8_t* p, size_t n, DisplayMode& m) {
  if (n < DisplayMode::kSize) return false;
  R r{p};
  get_mode(r, m);
  return true;
}
bool decode(const uint8_t* p, size_t n, Connector& c) {
  if (n < Connector::kSize) return false;
  R r{p};
  c.type = r.u8(); c.flags = r.u32();
  return true;
}
bool decode(const uint8_t* p, size_t n, SetBuffer& b) {
  if (n < SetBuffer::kSize) return false;
  R r{p};
  b.x = r.u32(); b.y = r.u32(); b.width = r.u32(); b.height = r.u32(); b.length = r.u32();
  b.compression = r.u8(); b.compressed_length = r.u32();
  return true;
}
bool decode(const uint8_t* p, size_t n, State& s) {
  if (n < State::kSize) return false;
  R r{p};
  get_mode(r, s.mode);
  s.format = r.u8(); s.connector = r.u8();
  return true;
}

std::string check_descriptor(const DisplayDescriptor& d) {
  char b[96];
  if (d.magic != kMagic) {
    std::snprintf(b, sizeof b, "bad magic 0x%08x (expected 0x%08x): not a GUD display", d.magic, kMagic);
    return b;
  }
  if (d.version == 0) return "protocol version 0";
  if (d.version > 1) return "protocol version " + std::to_string(d.version) + " is not supported (1 is)";
  if (d.max_width == 0 || d.max_height == 0) return "max_width or max_height is 0";
  if (d.min_width > d.max_width || d.min_height > d.max_height) return "min size exceeds max size";
  if (d.max_width > 16384 || d.max_height > 16384) return "size limits beyond 16384 pixels";
  return "";
}

unsigned format_bytes(uint8_t f) {
  switch (f) {
    case FORMAT_RGB565: return 2;
    case FORMAT_XRGB8888: return 4;
    default: return 0;
  }
}

const char* status_name(uint8_t s) {
  switch (s) {
    case STATUS_OK: return "ok";
    case STATUS_BUSY: return "busy";
    case STATUS_REQUEST_NOT_SUPPORTED: return "request not supported";
    case STATUS_PROTOCOL_ERROR: return "protocol error";
    case STATUS_INVALID_PARAMETER: return "invalid parameter";
    case STATUS_ERROR: return "error";
    default: return "unknown status";
  }
}

}  // namespace fixel::gud
