// boards/gud/gud_display.hpp - a GUD USB display as a fixel panel (host side).
//
// Owns: bring-up (GET_DESCRIPTOR and its checks, GET_FORMATS and the choice of
// RGB565 or XRGB8888, GET_CONNECTORS, GET_CONNECTOR_MODES and the choice of the
// preferred mode, SET_STATE_CHECK + SET_STATE_COMMIT, controller and display
// enable), and frame transfer: the dirty rectangle's lines are gathered into
// strips no larger than the device's max_buffer_size, each sent as SET_BUFFER
// followed by one bulk OUT of exactly the announced length. With the
// STATUS_ON_SET flag every SET request is followed by GET_STATUS polling.
// A frame is self-contained, so a failed one never corrupts the next; after
// a disconnect, init() reopens the device.
// Resource limits: the device chooses the mode, so a hostile or broken one
// could ask the host to buffer up to 16384 x 16384 x 4 bytes. init() refuses
// a mode beyond GudConfig's max_width / max_height / max_frame_bytes before
// anything is allocated for it (and before the device is told to commit it),
// and begin_frame() refuses to run unless init() succeeded.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fixel/display/panel.hpp"
#include "gud/gud_protocol.hpp"
#include "usb/usb_port.hpp"

namespace fixel::boards {

struct GudConfig {
  UsbMatch usb{0x1d50, 0x614d, "", 0};  // gud-pico's VID:PID
  bool prefer_xrgb8888 = false;
  unsigned timeout_ms = 1000;
  unsigned busy_polls = 50;  // GET_STATUS retries while the device says busy
  // Largest mode the host accepts: each side, and one frame's bytes in the chosen
  // format (the strip buffer is at most one frame). 64 MiB fits 4K XRGB8888.
  uint32_t max_width = 8192, max_height = 8192;
  uint64_t max_frame_bytes = uint64_t{64} << 20;
};

struct GudCounts {
  uint64_t set_buffers = 0, bulk_bytes = 0, control_bytes = 0, status_polls = 0;
};

class GudDisplay final : public display::Panel {
 public:
  GudDisplay(UsbOpener& opener, GudConfig cfg);
  display::BusStatus init() noexcept override;
  uint16_t width() const noexcept override { return mode_.hdisplay; }
  uint16_t height() const noexcept override { return mode_.vdisplay; }
  PixelFormat format() const noexcept override {
    return gud_format_ == gud::FORMAT_XRGB8888 ? PixelFormat::xrgb8888 : PixelFormat::rgb565_le;
  }
  bool begin_frame(const FrameInfo& info) noexcept override;
  bool write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept override;
  void end_frame(bool ok) noexcept override;

  const std::string& last_error() const { return error_; }
  const gud::DisplayDescriptor& descriptor() const { return desc_; }
  const GudCounts& counts() const { return counts_; }
  uint8_t gud_format() const { return gud_format_; }

 private:
  bool fail(display::BusStatus s, std::string why);
  int get(uint8_t req, uint16_t value, uint8_t* buf, uint16_t len);
  bool set(uint8_t req, uint16_t value, const uint8_t* data, uint16_t len, const char* what);
  bool poll_status(const char* what);
  bool send_strip();
  std::string check_mode_limits() const;

  UsbOpener& opener_;
  GudConfig cfg_;
  std::unique_ptr<UsbPort> port_;
  gud::DisplayDescriptor desc_;
  gud::DisplayMode mode_;
  uint8_t gud_format_ = 0;
  std::string error_;
  GudCounts counts_;
  // Frame state.
  display::Rect rect_{};
  size_t stride_ = 0;
  unsigned bpp_ = 2;
  uint32_t strip_rows_ = 0, strip_y0_ = 0, rows_in_strip_ = 0;
  std::vector<uint8_t> strip_;
  bool in_frame_ = false;
  bool ready_ = false;  // init() succeeded: mode_ and gud_format_ are checked
};

}  // namespace fixel::boards
