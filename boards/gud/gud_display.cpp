#include "gud/gud_display.hpp"

#include <cstdio>
#include <cstring>

namespace fixel::boards {

using display::BusStatus;

GudDisplay::GudDisplay(UsbOpener& opener, GudConfig cfg) : opener_(opener), cfg_(std::move(cfg)) {}

bool GudDisplay::fail(BusStatus s, std::string why) {
  if (status_ == BusStatus::ok) {
    status_ = s;
    error_ = "GUD: " + why;
  }
  in_frame_ = false;
  return false;
}

int GudDisplay::get(uint8_t req, uint16_t value, uint8_t* buf, uint16_t len) {
  const int rc = port_->control(kUsbDirIn | kUsbTypeVendor | kUsbRecipInterface, req, value,
                                port_->interface_number(), buf, len, cfg_.timeout_ms);
  if (rc > 0) counts_.control_bytes += static_cast<uint64_t>(rc);
  return rc;
}

bool GudDisplay::poll_status(const char* what) {
  if (!(desc_.flags & gud::FLAG_STATUS_ON_SET)) return true;
  for (unsigned i = 0; i <= cfg_.busy_polls; ++i) {
    uint8_t st = 0xFF;
    ++counts_.status_polls;
    const int rc = get(gud::REQ_GET_STATUS, 0, &st, 1);
    if (rc < 0) return fail(usb_error_status(rc), std::string(what) + ": GET_STATUS: " + usb_error_name(rc));
    if (rc != 1) return fail(BusStatus::protocol, std::string(what) + ": GET_STATUS returned no byte");
    if (st == gud::STATUS_OK) return true;
    if (st != gud::STATUS_BUSY) return fail(BusStatus::protocol, std::string(what) + ": device status " + gud::status_name(st));
  }
  return fail(BusStatus::timeout, std::string(what) + ": device stays busy");
}

bool GudDisplay::set(uint8_t req, uint16_t value, const uint8_t* data, uint16_t len, const char* what) {
  const int rc = port_->control(kUsbTypeVendor | kUsbRecipInterface, req, value, port_->interface_number(),
                                const_cast<uint8_t*>(data), len, cfg_.timeout_ms);
  if (rc < 0) return fail(usb_error_status(rc), std::string(what) + ": " + usb_error_name(rc));
  counts_.control_bytes += len;
  return poll_status(what);
}

// Empty when mode_ in gud_format_ is within the host's limits, else which field is not.
std::string GudDisplay::check_mode_limits() const {
  const auto over = [](const char* field, uint64_t v, const char* limit, uint64_t max) {
    return std::string("mode ") + field + " " + std::to_string(v) + " exceeds the host limit of " +
           std::to_string(max) + " (GudConfig::" + limit + ")";
  };
  if (mode_.hdisplay > cfg_.max_width) return over("hdisplay", mode_.hdisplay, "max_width", cfg_.max_width);
  if (mode_.vdisplay > cfg_.max_height) return over("vdisplay", mode_.vdisplay, "max_height", cfg_.max_height);
  const uint64_t bytes = uint64_t{mode_.hdisplay} * mode_.vdisplay * gud::format_bytes(gud_format_);
  if (bytes > cfg_.max_frame_bytes) {
    return "mode " + std::to_string(mode_.hdisplay) + "x" + std::to_string(mode_.vdisplay) + " (hdisplay x vdisplay) in " +
           (gud_format_ == gud::FORMAT_XRGB8888 ? "XRGB8888" : "RGB565") + " needs " + std::to_string(bytes) +
           " bytes per frame, above the host limit of " + std::to_string(cfg_.max_frame_bytes) +
           " (GudConfig::max_frame_bytes)";
  }
  return "";
}

BusStatus GudDisplay::init() noexcept {
  status_ = BusStatus::ok;
  error_.clear();
  in_frame_ = false;
  ready_ = false;
  strip_.clear();
  strip_.shrink_to_fit();
  port_.reset();
  int err = kUsbOk;
  port_ = opener_.open(cfg_.usb, &err);
  if (!port_) {
    char id[16];
    std::snprintf(id, sizeof id, "%04x:%04x", cfg_.usb.vid, cfg_.usb.pid);
    fail(usb_error_status(err), std::string("open ") + id + ": " + usb_error_name(err));
    return status_;
  }
  const std::string no_bulk = usb_missing_bulk(port_->endpoints(), false, true);
  if (!no_bulk.empty()) { fail(BusStatus::protocol, no_bulk); return status_; }
  uint8_t buf[256];
  // Descriptor.
  int rc = get(gud::REQ_GET_DESCRIPTOR, 0, buf, gud::DisplayDescriptor::kSize);
  if (rc < 0) { fail(usb_error_status(rc), std::string("GET_DESCRIPTOR: ") + usb_error_name(rc)); return status_; }
  if (!gud::decode(buf, static_cast<size_t>(rc), desc_)) {
    fail(BusStatus::protocol, "descriptor is " + std::to_string(rc) + " bytes, expected 30");
    return status_;
  }
  const std::string why = gud::check_descriptor(desc_);
  if (!why.empty()) { fail(BusStatus::protocol, "descriptor: " + why); return status_; }
  // Formats.
  rc = get(gud::REQ_GET_FORMATS, 0, buf, gud::kMaxFormats);
  if (rc < 0) { fail(usb_error_status(rc), std::string("GET_FORMATS: ") + usb_error_name(rc)); return status_; }
  bool has565 = false, has8888 = false;
  std::string offered;
  for (int i = 0; i < rc; ++i) {
    has565 |= buf[i] == gud::FORMAT_RGB565;
    has8888 |= buf[i] == gud::FORMAT_XRGB8888;
    char h[8];
    std::snprintf(h, sizeof h, " 0x%02x", buf[i]);
    offered += h;
  }
  if (!has565 && !has8888) {
    fail(BusStatus::protocol, "device offers formats" + (offered.empty() ? std::string(" (none)") : offered) +
                                  "; fixel needs RGB565 (0x40) or XRGB8888 (0x80)");
    return status_;
  }
  gud_format_ = (has8888 && (cfg_.prefer_xrgb8888 || !has565)) ? gud::FORMAT_XRGB8888 : gud::FORMAT_RGB565;
  // Connectors and modes (connector 0).
  rc = get(gud::REQ_GET_CONNECTORS, 0, buf, gud::Connector::kSize * 8);
  if (rc < 0) { fail(usb_error_status(rc), std::string("GET_CONNECTORS: ") + usb_error_name(rc)); return status_; }
  if (rc < static_cast<int>(gud::Connector::kSize)) { fail(BusStatus::protocol, "device reports no connector"); return status_; }
  std::vector<uint8_t> modes(gud::DisplayMode::kSize * 32);
  rc = get(gud::REQ_GET_CONNECTOR_MODES, 0, modes.data(), static_cast<uint16_t>(modes.size()));
  if (rc < 0) { fail(usb_error_status(rc), std::string("GET_CONNECTOR_MODES: ") + usb_error_name(rc)); return status_; }
  const size_t nmodes = static_cast<size_t>(rc) / gud::DisplayMode::kSize;
  if (nmodes == 0) { fail(BusStatus::protocol, "connector 0 has no display mode"); return status_; }
  gud::decode(modes.data(), gud::DisplayMode::kSize, mode_);
  for (size_t i = 0; i < nmodes; ++i) {
    gud::DisplayMode m;
    gud::decode(modes.data() + i * gud::DisplayMode::kSize, gud::DisplayMode::kSize, m);
    if (m.flags & gud::MODE_FLAG_PREFERRED) { mode_ = m; break; }
  }
  if (mode_.hdisplay == 0 || mode_.vdisplay == 0 || mode_.hdisplay > desc_.max_width || mode_.vdisplay > desc_.max_height) {
    fail(BusStatus::protocol, "mode " + std::to_string(mode_.hdisplay) + "x" + std::to_string(mode_.vdisplay) +
                                  " outside the descriptor's size limits");
    return status_;
  }
  // Before SET_STATE_CHECK: the device never commits a mode the host will not buffer.
  const std::string too_big = check_mode_limits();
  if (!too_big.empty()) { fail(BusStatus::protocol, too_big); return status_; }
  // State, then enable.
  gud::State st;
  st.mode = mode_;
  st.format = gud_format_;
  st.connector = 0;
  const auto sb = gud::encode(st);
  if (!set(gud::REQ_SET_STATE_CHECK, 0, sb.data(), static_cast<uint16_t>(sb.size()), "SET_STATE_CHECK")) return status_;
  if (!set(gud::REQ_SET_STATE_COMMIT, 0, nullptr, 0, "SET_STATE_COMMIT")) return status_;
  const uint8_t one = 1;
  if (!set(gud::REQ_SET_CONTROLLER_ENABLE, 0, &one, 1, "SET_CONTROLLER_ENABLE")) return status_;
  set(gud::REQ_SET_DISPLAY_ENABLE, 0, &one, 1, "SET_DISPLAY_ENABLE");
  ready_ = status_ == BusStatus::ok;
  return status_;
}

bool GudDisplay::begin_frame(const FrameInfo& info) noexcept {
  in_frame_ = false;
  // A lost device needs init() (reconnect); any other failure was confined
  // to its own frame, and this frame starts clean.
  if (!port_ || status_ == BusStatus::disconnected || status_ == BusStatus::absent ||
      status_ == BusStatus::permission) {
    if (status_ == BusStatus::ok) status_ = BusStatus::absent;
    return false;
  }
  // A failed init() may have left a half-read (possibly huge) mode behind: never size
  // buffers from it.
  if (!ready_) return fail(BusStatus::protocol, "begin_frame without a successful init()");
  status_ = BusStatus::ok;
  error_.clear();
  if (info.width != width() || info.height != height() || info.format != format()) {
    return fail(BusStatus::protocol, "frame size or format does not match the display mode");
  }
  if (!frame_rect(rect_)) return false;
  bpp_ = gud::format_bytes(gud_format_);
  stride_ = info.stride;
  const size_t row_bytes = static_cast<size_t>(rect_.w) * bpp_;
  strip_rows_ = rect_.h;
  if (desc_.max_buffer_size != 0) {
    const size_t fit = desc_.max_buffer_size / row_bytes;
    if (fit == 0) return fail(BusStatus::protocol, "max_buffer_size smaller than one line");
    if (fit < strip_rows_) strip_rows_ = static_cast<uint32_t>(fit);
  }
  strip_.assign(static_cast<size_t>(strip_rows_) * row_bytes, 0);
  strip_y0_ = rect_.y;
  rows_in_strip_ = 0;
  in_frame_ = true;
  return true;
}

bool GudDisplay::send_strip() {
  if (rows_in_strip_ == 0) return true;
  gud::SetBuffer b;
  b.x = rect_.x;
  b.y = strip_y0_;
  b.width = rect_.w;
  b.height = rows_in_strip_;
  b.length = static_cast<uint32_t>(rows_in_strip_ * rect_.w * bpp_);
  const auto req = gud::encode(b);
  ++counts_.set_buffers;
  if (!set(gud::REQ_SET_BUFFER, 0, req.data(), static_cast<uint16_t>(req.size()), "SET_BUFFER")) return false;
  int done = 0;
  const uint8_t ep = port_->bulk_out_endpoint() != 0 ? port_->bulk_out_endpoint() : gud::kBulkEp;
  const int rc = port_->bulk_out(ep, strip_.data(), static_cast<int>(b.length), &done, cfg_.timeout_ms);
  if (done > 0) counts_.bulk_bytes += static_cast<uint64_t>(done);
  if (rc != kUsbOk) return fail(usb_error_status(rc), std::string("bulk transfer: ") + usb_error_name(rc));
  if (done != static_cast<int>(b.length)) {
    return fail(BusStatus::short_write, "bulk transfer moved " + std::to_string(done) + " of " + std::to_string(b.length) + " bytes");
  }
  strip_y0_ += rows_in_strip_;
  rows_in_strip_ = 0;
  return true;
}

bool GudDisplay::write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept {
  if (!in_frame_) return false;
  const size_t row_bytes = static_cast<size_t>(rect_.w) * bpp_;
  for (uint16_t i = 0; i < count; ++i) {
    const uint32_t line = static_cast<uint32_t>(y) + i;
    if (line < rect_.y || line >= static_cast<uint32_t>(rect_.y) + rect_.h) continue;
    std::memcpy(strip_.data() + rows_in_strip_ * row_bytes, data + i * stride_ + rect_.x * bpp_, row_bytes);
    if (++rows_in_strip_ == strip_rows_ && !send_strip()) return false;
  }
  return true;
}

void GudDisplay::end_frame(bool ok) noexcept {
  if (in_frame_) send_strip();
  if (!ok && status_ == BusStatus::ok) status_ = BusStatus::protocol;
  in_frame_ = false;
  dirty_ = display::Rect{};
}

}  // namespace fixel::boards
