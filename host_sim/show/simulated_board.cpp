#include "show/simulated_board.hpp"

#include "devsim/dcs_panel_sim.hpp"
#include "devsim/ft232h_sim.hpp"
#include "devsim/gud_sim.hpp"
#include "devsim/spi_device.hpp"
#include "devsim/ssd0323_sim.hpp"
#include "devsim/ssd1306_sim.hpp"
#include "devsim/ssd1351_sim.hpp"
#include "common/clock.hpp"
#include "fbdev/fb_panel.hpp"
#include "fixel/display/dcs_panel.hpp"
#include "fixel/display/ssd0323.hpp"
#include "fixel/display/ssd1306.hpp"
#include "fixel/display/ssd1351.hpp"
#include "ft232h/ft232h_bus.hpp"
#include "gud/gud_display.hpp"
#include "usb/fault_port.hpp"

namespace fixel::boards {

using namespace fixel::devsim;
using display::Panel;

namespace {

// Frame coordinates (x, y) -> glass coordinates for rotation r (clockwise).
void to_glass(uint32_t x, uint32_t y, uint8_t r, uint32_t gw, uint32_t gh, uint32_t& u, uint32_t& v) {
  switch (r & 3u) {
    case 1: u = gw - 1 - y; v = x; break;
    case 2: u = gw - 1 - x; v = gh - 1 - y; break;
    case 3: u = y; v = gh - 1 - x; break;
    default: u = x; v = y; break;
  }
}

void put_px(PixelFormat f, uint8_t* line, uint32_t x, uint32_t v) {
  switch (f) {
    case PixelFormat::rgb565_be: line[2 * x] = uint8_t(v >> 8); line[2 * x + 1] = uint8_t(v); break;
    case PixelFormat::rgb565_le: line[2 * x] = uint8_t(v); line[2 * x + 1] = uint8_t(v >> 8); break;
    case PixelFormat::rgb666:
      line[3 * x] = uint8_t(((v >> 12) & 63) << 2); line[3 * x + 1] = uint8_t(((v >> 6) & 63) << 2); line[3 * x + 2] = uint8_t((v & 63) << 2);
      break;
    case PixelFormat::xrgb8888: for (uint32_t i = 0; i < 4; ++i) line[4 * x + i] = uint8_t(v >> (8 * i)); break;
    case PixelFormat::grey4:
      line[x / 2] = uint8_t((x & 1) ? ((line[x / 2] & 0xF0) | (v & 15)) : ((line[x / 2] & 0x0F) | ((v & 15) << 4)));
      break;
    case PixelFormat::mono1:
      if (v) line[x / 8] = uint8_t(line[x / 8] | (0x80 >> (x % 8))); else line[x / 8] = uint8_t(line[x / 8] & ~(0x80 >> (x % 8)));
      break;
    default: break;
  }
}

// Builds a frame from a glass reader: px(u, v) returns the value to pack.
template <class F>
std::vector<uint8_t> unrotate(PixelFormat f, uint32_t w, uint32_t h, uint8_t rot, uint32_t gw, uint32_t gh, F px) {
  const size_t lb = line_bytes(f, w);
  std::vector<uint8_t> out(lb * h, 0);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      uint32_t u, v;
      to_glass(x, y, rot, gw, gh, u, v);
      put_px(f, out.data() + y * lb, x, px(u, v));
    }
  return out;
}

DcsGlass glass_for(const std::string& panel) {
  if (panel == "st7789-240x240") return glass_st7789_240x240();
  if (panel == "st7789-240x320") return glass_st7789_240x320();
  if (panel == "ili9341-240x320") return glass_ili9341_240x320();
  if (panel == "st7735-128x160") return glass_st7735_128x160();
  if (panel == "gc9a01-240x240") return glass_gc9a01_240x240();
  throw BoardError("no simulator for panel '" + panel + "'");
}

PixelFormat dcs_format(const BoardDesc& d) { return d.format == "rgb666" ? PixelFormat::rgb666 : PixelFormat::rgb565_be; }

// DCS panel on a perfect wire (spidev boards) or behind the FT232H simulator.
class DcsBoard final : public SimulatedBoard {
 public:
  explicit DcsBoard(const BoardDesc& d) : d_(d), sim_(glass_for(d.panel)) {
    const display::DcsPanelDesc* pd = display::find_dcs_panel(d.panel.c_str());
    if (!pd) throw BoardError("unknown DCS panel '" + d.panel + "'");
    if (d.transport == "ft232h") {
      Ft232hConfig cfg;
      cfg.dc_pin = d.dc;
      cfg.reset_pin = d.reset;
      cfg.backlight_pin = d.backlight;
      cfg.hz = d.hz;
      bridge_ = std::make_unique<Ft232hSim>(sim_, d.dc, d.reset, [this] { return clock_.now_us(); });
      port_ = std::make_unique<BridgePort>(*bridge_);
      opener_ = std::make_unique<OneOpener>(*port_);
      ft_ = std::make_unique<Ft232hBus>(*opener_, clock_, cfg);
      if (ft_->open() != display::BusStatus::ok) throw BoardError("simulated FT232H: " + ft_->last_error());
      bus_ = ft_.get();
    } else {
      wire_ = std::make_unique<SimBus>(sim_, d.hz);
      bus_ = wire_.get();
    }
    panel_ = std::make_unique<display::DcsPanel>(*bus_, *pd, d.rotation, dcs_format(d));
  }
  Panel& panel() override { return *panel_; }
  std::vector<uint8_t> shown_frame() const override {
    const auto vis = sim_.visible();
    const auto& g = sim_.glass();
    const PixelFormat f = dcs_format(d_);
    return unrotate(f, panel_->width(), panel_->height(), d_.rotation, g.w, g.h, [&](uint32_t u, uint32_t v) {
      const Rgb666 c = vis[v * g.w + u];
      if (f == PixelFormat::rgb666) return uint32_t(c.r) << 12 | uint32_t(c.g) << 6 | c.b;
      return uint32_t(c.r >> 1) << 11 | uint32_t(c.g) << 5 | uint32_t(c.b >> 1);  // exact inverse of 565 -> 666
    });
  }
  std::vector<std::string> errors() const override {
    auto e = sim_.errors();
    if (bridge_) e.insert(e.end(), bridge_->errors().begin(), bridge_->errors().end());
    return e;
  }
  std::string display_problem() const override { return sim_.display_problem(); }
  uint64_t wire_bytes() const override { return ft_ ? ft_->counts().usb_bytes : wire_->counts().total(); }

 private:
  struct BridgePort final : UsbPort {
    explicit BridgePort(Ft232hSim& s) : s_(s) {}
    int control(uint8_t rt, uint8_t req, uint16_t value, uint16_t index, uint8_t*, uint16_t, unsigned) override {
      if (rt & kUsbDirIn) return kUsbPipe;
      return s_.control_out(req, value, index) < 0 ? kUsbPipe : 0;
    }
    int bulk_out(uint8_t, const uint8_t* p, int n, int* t, unsigned) override { s_.bulk_out(p, size_t(n)); *t = n; return kUsbOk; }
    int bulk_in(uint8_t, uint8_t* p, int n, int* t, unsigned) override { *t = int(s_.bulk_in(p, size_t(n))); return kUsbOk; }
    Ft232hSim& s_;
  };
  struct OneOpener final : UsbOpener {
    explicit OneOpener(UsbPort& p) : p_(p) {}
    std::unique_ptr<UsbPort> open(const UsbMatch&, int* err) override {
      *err = kUsbOk;
      return std::make_unique<FaultPort>(p_);  // a thin non-owning wrapper
    }
    UsbPort& p_;
  };
  BoardDesc d_;
  VirtualClock clock_;
  DcsPanelSim sim_;
  std::unique_ptr<Ft232hSim> bridge_;
  std::unique_ptr<BridgePort> port_;
  std::unique_ptr<OneOpener> opener_;
  std::unique_ptr<Ft232hBus> ft_;
  std::unique_ptr<SimBus> wire_;
  display::Bus* bus_ = nullptr;
  std::unique_ptr<display::DcsPanel> panel_;
};

template <class Sim, class Drv>
class SpiBoard final : public SimulatedBoard {
 public:
  template <class... A>
  SpiBoard(const BoardDesc& d, Sim* s, A... a) : d_(d), sim_(s), wire_(*sim_, d.hz), panel_(wire_, a...) {}
  Panel& panel() override { return panel_; }
  std::vector<uint8_t> shown_frame() const override;
  std::vector<std::string> errors() const override { return sim_->errors(); }
  std::string display_problem() const override { return sim_->display_problem(); }
  uint64_t wire_bytes() const override { return wire_.counts().total(); }

 private:
  BoardDesc d_;
  std::unique_ptr<Sim> sim_;
  SimBus wire_;
  Drv panel_;
};

template <>
std::vector<uint8_t> SpiBoard<Ssd1351Sim, display::Ssd1351Panel>::shown_frame() const {
  const auto vis = sim_->visible();
  return unrotate(PixelFormat::rgb565_be, panel_.width(), panel_.height(), d_.rotation, 128, 128,
                  [&](uint32_t u, uint32_t v) { return uint32_t(vis[v * 128 + u]); });
}
template <>
std::vector<uint8_t> SpiBoard<Ssd0323Sim, display::Ssd0323Panel>::shown_frame() const { return sim_->visible(); }
template <>
std::vector<uint8_t> SpiBoard<Ssd1306Sim, display::Ssd1306Panel>::shown_frame() const {
  const auto vis = sim_->visible();
  const uint32_t h = panel_.height();
  return unrotate(PixelFormat::mono1, 128, h, d_.rotation, 128, h, [&](uint32_t u, uint32_t v) { return uint32_t(vis[v * 128 + u]); });
}

class GudBoard final : public SimulatedBoard {
 public:
  explicit GudBoard(const BoardDesc& d) : sim_(cfg(d)), port_(sim_), opener_(port_), panel_(opener_, gcfg(d)) {}
  Panel& panel() override { return panel_; }
  std::vector<uint8_t> shown_frame() const override { return sim_.frame(); }
  std::vector<std::string> errors() const override { return sim_.errors(); }
  std::string display_problem() const override { return sim_.enabled() ? "" : "display not enabled"; }
  uint64_t wire_bytes() const override { return panel_.counts().bulk_bytes + panel_.counts().control_bytes; }

 private:
  static GudSimConfig cfg(const BoardDesc& d) { GudSimConfig c; c.width = d.width; c.height = d.height; return c; }
  static GudConfig gcfg(const BoardDesc& d) { GudConfig g; g.prefer_xrgb8888 = d.format == "xrgb8888"; return g; }
  struct Port final : UsbPort {
    explicit Port(GudSim& s) : s_(s) {}
    int control(uint8_t rt, uint8_t req, uint16_t value, uint16_t, uint8_t* p, uint16_t n, unsigned) override {
      const int rc = (rt & kUsbDirIn) ? s_.control_in(req, value, p, n) : s_.control_out(req, value, p, n);
      return rc < 0 ? kUsbPipe : rc;
    }
    int bulk_out(uint8_t, const uint8_t* p, int n, int* t, unsigned) override { *t = s_.bulk_out(p, size_t(n)); return kUsbOk; }
    int bulk_in(uint8_t, uint8_t*, int, int* t, unsigned) override { *t = 0; return kUsbPipe; }
    GudSim& s_;
  };
  struct Opener final : UsbOpener {
    explicit Opener(UsbPort& p) : p_(p) {}
    std::unique_ptr<UsbPort> open(const UsbMatch&, int* err) override { *err = kUsbOk; return std::make_unique<FaultPort>(p_); }
    UsbPort& p_;
  };
  GudSim sim_;
  Port port_;
  Opener opener_;
  GudDisplay panel_;
};

class FbBoard final : public SimulatedBoard {
 public:
  explicit FbBoard(const BoardDesc& d) : mem_(1600 * 600, 0), panel_(mem_.data(), mem_.size(), geom(), d.fb_x, d.fb_y, d.width, d.height) {}
  Panel& panel() override { return panel_; }
  std::vector<uint8_t> shown_frame() const override {
    const size_t lb = size_t(panel_.width()) * 2;
    std::vector<uint8_t> out;
    for (uint32_t y = 0; y < panel_.height(); ++y) {
      const uint8_t* p = mem_.data() + size_t(y) * 1600;
      out.insert(out.end(), p, p + lb);
    }
    return out;
  }
  std::vector<std::string> errors() const override { return panel_.error().empty() ? std::vector<std::string>{} : std::vector<std::string>{panel_.error()}; }
  std::string display_problem() const override { return ""; }
  uint64_t wire_bytes() const override { return 0; }

 private:
  static FbGeometry geom() {
    FbGeometry g;
    g.xres = 800; g.yres = 600; g.bits_per_pixel = 16; g.line_length = 1600;
    g.red_offset = 11; g.red_length = 5; g.green_offset = 5; g.green_length = 6; g.blue_length = 5;
    return g;
  }
  std::vector<uint8_t> mem_;
  FbPanel panel_;
};

}  // namespace

bool has_simulated_path(const BoardDesc& d) {
  return d.transport.rfind("mcu-", 0) != 0 || d.transport == "mcu-spi" || d.panel == "ssd0323";
}

std::unique_ptr<SimulatedBoard> make_simulated_board(const BoardDesc& d) {
  if (!has_simulated_path(d))
    throw BoardError("board '" + d.name + "' is firmware-only (" + d.transport + "); see firmware/README.md");
  // An MCU's SPI to a DCS panel (ST7789, ...): the same wire and panel simulation as spidev.
  if (d.transport == "mcu-spi") return std::make_unique<DcsBoard>(d);
  if (d.transport.rfind("mcu-", 0) == 0) return std::make_unique<SpiBoard<Ssd0323Sim, display::Ssd0323Panel>>(d, new Ssd0323Sim);
  if (d.transport == "gud") return std::make_unique<GudBoard>(d);
  if (d.transport == "fbdev") return std::make_unique<FbBoard>(d);
  if (d.panel == "ssd1351-128x128") return std::make_unique<SpiBoard<Ssd1351Sim, display::Ssd1351Panel>>(d, new Ssd1351Sim, d.rotation, uint16_t(128));
  if (d.panel == "ssd0323") return std::make_unique<SpiBoard<Ssd0323Sim, display::Ssd0323Panel>>(d, new Ssd0323Sim);
  if (d.panel == "ssd1306-128x64" || d.panel == "ssd1306-128x32") {
    const unsigned rows = d.panel == "ssd1306-128x32" ? 32 : 64;
    return std::make_unique<SpiBoard<Ssd1306Sim, display::Ssd1306Panel>>(d, new Ssd1306Sim(rows), d.rotation, uint16_t(rows));
  }
  return std::make_unique<DcsBoard>(d);
}

}  // namespace fixel::boards
