// lm3s6965evb: renders a 128x64 grey4 Phong scene (FIXEL_SCENE_HEADER /
// FIXEL_SCENE_NS: firmware/scenes/oled-sphere.json or oled-torus.json) with the fixel core straight into the SSD0323 OLED: the portable panel
// driver is the renderer's line sink, each finished line goes out over SSI0.
// No frame buffer: the OLED's own GRAM is the only copy of the image.
#include "fixel/display/ssd0323.hpp"
#include "fixel/renderer.hpp"
#include "lm3s6965evb/oled_panel_bus.hpp"
#include "app_config.hpp"
#include "runtime.hpp"
#include FIXEL_SCENE_HEADER
#include "scene_util.hpp"
#include "semihost.hpp"
#include "stats_out.hpp"

namespace {
namespace S = fw::scenes::FIXEL_SCENE_NS;

// Passes everything to the board's bus and also logs it on the console
// ("FIXEL SPI c|d <hex>", "FIXEL SPI reset 0|1"), so that the host test can
// replay exactly these bytes into host_sim's SSD0323 simulator and require
// simulator and emulator to show the same picture.
class TeeBus final : public fixel::display::Bus {
 public:
  explicit TeeBus(fixel::display::Bus& inner) : inner_(inner) {}
  void write(fixel::display::Dc dc, fixel::display::Rate rate, const uint8_t* p, size_t n) override {
    static const char kHex[] = "0123456789abcdef";
    fw::semihost::write(dc == fixel::display::Dc::data ? "FIXEL SPI d " : "FIXEL SPI c ");
    char buf[64];
    size_t k = 0;
    for (size_t i = 0; i < n; ++i) {
      buf[k++] = kHex[p[i] >> 4];
      buf[k++] = kHex[p[i] & 15];
      if (k == sizeof buf) {
        fw::semihost::write(buf, k);
        k = 0;
      }
    }
    fw::semihost::write(buf, k);
    fw::semihost::write("\n");
    inner_.write(dc, rate, p, n);
  }
  void set_reset(bool asserted) override {
    fw::semihost::write(asserted ? "FIXEL SPI reset 1\n" : "FIXEL SPI reset 0\n");
    inner_.set_reset(asserted);
  }
  void delay_us(uint32_t us) override { inner_.delay_us(us); }

 private:
  fixel::display::Bus& inner_;
};

alignas(8) uint8_t g_arena[24 * 1024];
}  // namespace

int main() {
  fw::lm3s::OledPanelBus board_bus;
  TeeBus bus(board_bus);
  fixel::display::Ssd0323Panel panel(bus);
  if (panel.init() != fixel::display::BusStatus::ok) return 10;
  const fixel::RendererLimits& limits = S::kLimits;  // baked by fixel-scenegen (limits_for)
  const int rc = fw::render_and_report(S::kScene, limits, fw::scene_target(S::kWidth, S::kHeight, S::kFormat, S::kDither),
                                       panel, g_arena, sizeof g_arena, "oled");
  if (rc != 0) return rc;
  fw::report_memory();
  fw::frame_done_and_idle();
}
