// boards/gud/gud_protocol.hpp - GUD wire format (Linux include/drm/gud.h).
//
// Owns: request codes, pixel format codes, status codes, and the packed
// little-endian request structures, with encoders/decoders that never read
// past the bytes given. Shared by the host (gud_display) and, through
// devsim/gud_sim, by the device simulator.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fixel::gud {

constexpr uint32_t kMagic = 0x1d50614d;
constexpr uint8_t REQ_GET_STATUS = 0x00;
constexpr uint8_t REQ_GET_DESCRIPTOR = 0x01;
constexpr uint8_t REQ_GET_FORMATS = 0x40;
constexpr uint8_t REQ_GET_PROPERTIES = 0x41;
constexpr uint8_t REQ_GET_CONNECTORS = 0x50;
constexpr uint8_t REQ_GET_CONNECTOR_STATUS = 0x54;
constexpr uint8_t REQ_GET_CONNECTOR_MODES = 0x55;
constexpr uint8_t REQ_SET_BUFFER = 0x60;
constexpr uint8_t REQ_SET_STATE_CHECK = 0x61;
constexpr uint8_t REQ_SET_STATE_COMMIT = 0x62;
constexpr uint8_t REQ_SET_CONTROLLER_ENABLE = 0x63;
constexpr uint8_t REQ_SET_DISPLAY_ENABLE = 0x64;

constexpr uint32_t FLAG_STATUS_ON_SET = 1u << 0;
constexpr uint32_t MODE_FLAG_PREFERRED = 1u << 10;

constexpr uint8_t FORMAT_R1 = 0x01, FORMAT_R8 = 0x08, FORMAT_RGB332 = 0x30, FORMAT_RGB565 = 0x40,
                  FORMAT_XRGB8888 = 0x80, FORMAT_RGB888 = 0x50, FORMAT_ARGB8888 = 0x81;
constexpr uint8_t STATUS_OK = 0, STATUS_BUSY = 1, STATUS_REQUEST_NOT_SUPPORTED = 2, STATUS_PROTOCOL_ERROR = 3,
                  STATUS_INVALID_PARAMETER = 4, STATUS_ERROR = 5;
constexpr uint8_t kMaxFormats = 16;
constexpr uint8_t kBulkEp = 0x01;  // gud-pico: bulk OUT endpoint 1

struct DisplayDescriptor {  // gud_display_descriptor_req, 30 bytes
  uint32_t magic = kMagic;
  uint8_t version = 1;
  uint32_t flags = 0;
  uint8_t compression = 0;
  uint32_t max_buffer_size = 0;
  uint32_t min_width = 0, max_width = 0, min_height = 0, max_height = 0;
  static constexpr size_t kSize = 30;
};
struct DisplayMode {  // gud_display_mode_req, 24 bytes
  uint32_t clock = 0;
  uint16_t hdisplay = 0, hsync_start = 0, hsync_end = 0, htotal = 0;
  uint16_t vdisplay = 0, vsync_start = 0, vsync_end = 0, vtotal = 0;
  uint32_t flags = 0;
  static constexpr size_t kSize = 24;
};
struct Connector {  // gud_connector_descriptor_req, 5 bytes
  uint8_t type = 0;
  uint32_t flags = 0;
  static constexpr size_t kSize = 5;
};
struct SetBuffer {  // gud_set_buffer_req, 25 bytes
  uint32_t x = 0, y = 0, width = 0, height = 0, length = 0;
  uint8_t compression = 0;
  uint32_t compressed_length = 0;
  static constexpr size_t kSize = 25;
};
struct State {  // gud_state_req without properties, 26 bytes
  DisplayMode mode;
  uint8_t format = 0;
  uint8_t connector = 0;
  static constexpr size_t kSize = 26;
};

std::vector<uint8_t> encode(const DisplayDescriptor& d);
std::vector<uint8_t> encode(const DisplayMode& m);
std::vector<uint8_t> encode(const Connector& c);
std::vector<uint8_t> encode(const SetBuffer& b);
std::vector<uint8_t> encode(const State& s);
// Decoders return false when fewer than kSize bytes are given.
bool decode(const uint8_t* p, size_t n, DisplayDescriptor& d);
bool decode(const uint8_t* p, size_t n, DisplayMode& m);
bool decode(const uint8_t* p, size_t n, Connector& c);
bool decode(const uint8_t* p, size_t n, SetBuffer& b);
bool decode(const uint8_t* p, size_t n, State& s);

// Empty when the descriptor is usable, else what is wrong with it (the
// checks Linux's gud driver makes, plus sanity limits).
std::string check_descriptor(const DisplayDescriptor& d);
// Bytes per pixel of the formats fixel renders (RGB565, XRGB8888); 0 otherwise.
unsigned format_bytes(uint8_t format);
const char* status_name(uint8_t status);

}  // namespace fixel::gud
