#include "show/real_board.hpp"

#include "common/clock.hpp"
#include "fbdev/fb_device.hpp"
#include "fixel/display/dcs_panel.hpp"
#include "fixel/display/ssd0323.hpp"
#include "fixel/display/ssd1306.hpp"
#include "fixel/display/ssd1351.hpp"
#include "ft232h/ft232h_bus.hpp"
#include "gud/gud_display.hpp"
#include "spidev-gpiod/gpiod_lines.hpp"
#include "spidev-gpiod/linux_spidev.hpp"
#include "spidev-gpiod/spidev_bus.hpp"

namespace fixel::boards {

using display::BusStatus;

namespace {

// Core panels have no virtual destructor (no heap on the MCU side): own them
// through a small host-side box.
struct PanelBox {
  virtual ~PanelBox() = default;
  virtual display::Panel& get() = 0;
};
template <class T>
struct PanelBoxT final : PanelBox {
  template <class... A>
  explicit PanelBoxT(A&&... a) : p(std::forward<A>(a)...) {}
  display::Panel& get() override { return p; }
  T p;
};
template <class T, class... A>
std::unique_ptr<PanelBox> box(A&&... a) { return std::make_unique<PanelBoxT<T>>(std::forward<A>(a)...); }

std::unique_ptr<PanelBox> make_spi_panel(display::Bus& bus, const BoardDesc& d) {
  if (const display::DcsPanelDesc* pd = display::find_dcs_panel(d.panel.c_str())) {
    return box<display::DcsPanel>(bus, *pd, d.rotation,
                                  d.format == "rgb666" ? PixelFormat::rgb666 : PixelFormat::rgb565_be);
  }
  if (d.panel == "ssd1351-128x128") return box<display::Ssd1351Panel>(bus, d.rotation);
  if (d.panel == "ssd0323") return box<display::Ssd0323Panel>(bus);
  if (d.panel == "ssd1306-128x64") return box<display::Ssd1306Panel>(bus, d.rotation, uint16_t(64));
  if (d.panel == "ssd1306-128x32") return box<display::Ssd1306Panel>(bus, d.rotation, uint16_t(32));
  throw BoardError("board '" + d.name + "': unknown panel '" + d.panel + "'");
}

void init_or_throw(display::Panel& p, const std::string& what, const std::string& err) {
  const BusStatus s = p.init();
  if (s != BusStatus::ok) throw BoardError(what + ": panel init failed: " + display::bus_status_name(s) + (err.empty() ? "" : " (" + err + ")"));
}

#if defined(FIXEL_WITH_GPIOD)
class SpidevBoard final : public RealBoard {
 public:
  explicit SpidevBoard(const BoardDesc& d) {
    int err = 0;
    std::string why;
    spi_ = open_linux_spidev(d.spi_device, &err, &why);
    if (!spi_) throw BoardError("board '" + d.name + "': " + why);
    gpio_ = open_gpiod_lines(d.gpiochip, {d.dc, d.reset, d.backlight}, &why);
    if (!gpio_) throw BoardError("board '" + d.name + "': " + why);
    SpidevConfig c;
    c.device = d.spi_device;
    c.mode = d.spi_mode;
    c.hz = d.hz;
    c.command_hz = d.command_hz;
    c.bufsiz = read_spidev_bufsiz();
    c.dc_line = d.dc;
    c.reset_line = d.reset;
    c.backlight_line = d.backlight;
    bus_ = std::make_unique<SpidevBus>(*spi_, *gpio_, clock_, c);
    if (bus_->configure() != BusStatus::ok) throw BoardError("board '" + d.name + "': " + bus_->last_error());
    panel_ = make_spi_panel(*bus_, d);
    init_or_throw(panel_->get(), "board '" + d.name + "'", bus_->last_error());
  }
  display::Panel& panel() override { return panel_->get(); }
  bool recover() override { bus_->clear_status(); return true; }
  uint64_t wire_bytes() const override { return bus_->counts().bytes; }
  std::string last_error() const override { return bus_->last_error(); }

 private:
  SteadyClock clock_;
  std::unique_ptr<SpiPort> spi_;
  std::unique_ptr<GpioPort> gpio_;
  std::unique_ptr<SpidevBus> bus_;
  std::unique_ptr<PanelBox> panel_;
};
#endif

#if defined(FIXEL_WITH_LIBUSB)
class Ft232hBoard final : public RealBoard {
 public:
  explicit Ft232hBoard(const BoardDesc& d) : opener_(make_libusb_opener()) {
    Ft232hConfig c;
    c.usb = UsbMatch{d.vid, d.pid, d.serial, 0};
    c.hz = d.hz;
    c.dc_pin = d.dc;
    c.reset_pin = d.reset;
    c.backlight_pin = d.backlight;
    bus_ = std::make_unique<Ft232hBus>(*opener_, clock_, c);
    if (bus_->open() != BusStatus::ok) throw BoardError("board '" + d.name + "': " + bus_->last_error());
    panel_ = make_spi_panel(*bus_, d);
    init_or_throw(panel_->get(), "board '" + d.name + "'", bus_->last_error());
  }
  display::Panel& panel() override { return panel_->get(); }
  bool recover() override {
    bus_->clear_status();
    if (bus_->status() != BusStatus::ok) return false;
    if (bus_->take_reconnected()) return panel_->get().init() == BusStatus::ok;
    return true;
  }
  uint64_t wire_bytes() const override { return bus_->counts().usb_bytes; }
  std::string last_error() const override { return bus_->last_error(); }

 private:
  SteadyClock clock_;
  std::unique_ptr<UsbOpener> opener_;
  std::unique_ptr<Ft232hBus> bus_;
  std::unique_ptr<PanelBox> panel_;
};

class GudBoard final : public RealBoard {
 public:
  explicit GudBoard(const BoardDesc& d) : opener_(make_libusb_opener()) {
    GudConfig c;
    c.usb = UsbMatch{d.vid, d.pid, d.serial, 0};
    c.prefer_xrgb8888 = d.format == "xrgb8888";
    gud_ = std::make_unique<GudDisplay>(*opener_, c);
    if (gud_->init() != BusStatus::ok) throw BoardError("board '" + d.name + "': " + gud_->last_error());
  }
  display::Panel& panel() override { return *gud_; }
  bool recover() override {
    const BusStatus s = gud_->last_status();
    if (s == BusStatus::disconnected || s == BusStatus::absent) return gud_->init() == BusStatus::ok;
    return true;
  }
  uint64_t wire_bytes() const override { return gud_->counts().bulk_bytes + gud_->counts().control_bytes; }
  std::string last_error() const override { return gud_->last_error(); }

 private:
  std::unique_ptr<UsbOpener> opener_;
  std::unique_ptr<GudDisplay> gud_;
};
#endif

class FbdevBoard final : public RealBoard {
 public:
  explicit FbdevBoard(const BoardDesc& d) {
    BusStatus s;
    std::string why;
    dev_ = FbDevice::open(d.fb_device, &s, &why);
    if (!dev_) throw BoardError("board '" + d.name + "': " + why);
    panel_ = std::make_unique<FbPanel>(dev_->memory(), dev_->size(), dev_->geometry(), d.fb_x, d.fb_y, d.width, d.height);
    if (panel_->init() != BusStatus::ok) throw BoardError("board '" + d.name + "': " + panel_->error());
  }
  display::Panel& panel() override { return *panel_; }
  bool recover() override { return true; }
  uint64_t wire_bytes() const override { return 0; }
  std::string last_error() const override { return panel_->error(); }

 private:
  std::unique_ptr<FbDevice> dev_;
  std::unique_ptr<FbPanel> panel_;
};

}  // namespace

std::unique_ptr<RealBoard> open_real_board(const BoardDesc& d) {
  if (d.transport == "fbdev") return std::make_unique<FbdevBoard>(d);
  if (d.transport == "spidev") {
#if defined(FIXEL_WITH_GPIOD)
    return std::make_unique<SpidevBoard>(d);
#else
    throw BoardError("board '" + d.name + "' needs spidev + libgpiod, which this build does not have (libgpiod-dev)");
#endif
  }
  if (d.transport == "ft232h" || d.transport == "gud") {
#if defined(FIXEL_WITH_LIBUSB)
    if (d.transport == "ft232h") return std::make_unique<Ft232hBoard>(d);
    return std::make_unique<GudBoard>(d);
#else
    throw BoardError("board '" + d.name + "' needs libusb-1.0, which this build does not have (libusb-1.0-0-dev)");
#endif
  }
  throw BoardError("board '" + d.name + "' has no host transport (" + d.transport + "): it runs as firmware; see firmware/README.md");
}

}  // namespace fixel::boards
