// Built-in MIPI DCS panel descriptions. Init sequences are records
// (cmd, nparams, params...; 0x00,1,ms = sleep), written from the controllers'
// datasheet power-on sequences: reset, sleep out (120 ms before the next
// sleep command), display settings, display on. COLMOD and MADCTL in them
// are defaults; DcsPanel resends both for the configured format and rotation.
#include "fixel/display/dcs.hpp"
#include "fixel/display/dcs_panel.hpp"

namespace fixel::display {

namespace {

constexpr uint8_t kSt7789Init[] = {
    0x01, 0, 0x00, 1, 150,                    // SWRESET; >= 120 ms before SLPOUT
    0x11, 0, 0x00, 1, 120,                    // SLPOUT; 120 ms for the supply to settle
    0x3A, 1, 0x55,                            // COLMOD 16 bit (power-on default is 18)
    0x36, 1, 0x00,                            // MADCTL
    0xB2, 5, 0x0C, 0x0C, 0x00, 0x33, 0x33,    // PORCTRL (datasheet default)
    0xB7, 1, 0x35,                            // GCTRL
    0xBB, 1, 0x19,                            // VCOMS
    0xC0, 1, 0x2C,                            // LCMCTRL
    0xC2, 1, 0x01,                            // VDVVRHEN
    0xC3, 1, 0x12,                            // VRHS
    0xC4, 1, 0x20,                            // VDVS
    0xC6, 1, 0x0F,                            // FRCTRL2: 60 Hz
    0xD0, 2, 0xA4, 0xA1,                      // PWCTRL1
    0x21, 0,                                  // INVON: IPS glass is normally-black
    0x13, 0, 0x00, 1, 10,                     // NORON
    0x29, 0, 0x00, 1, 10,                     // DISPON
};

constexpr uint8_t kIli9341Init[] = {
    0x01, 0, 0x00, 1, 150,                    // SWRESET
    0x28, 0,                                  // DISPOFF
    0xC0, 1, 0x23,                            // PWCTR1 GVDD 4.6 V
    0xC1, 1, 0x10,                            // PWCTR2
    0xC5, 2, 0x3E, 0x28,                      // VMCTR1
    0xC7, 1, 0x86,                            // VMCTR2
    0x3A, 1, 0x55,                            // PIXSET 16 bit
    0x36, 1, 0x48,                            // MADCTL MX|BGR
    0xB1, 2, 0x00, 0x18,                      // FRMCTR1 79 Hz
    0xB6, 3, 0x08, 0x82, 0x27,                // DFUNCTR
    0x26, 1, 0x01,                            // GAMSET curve 1
    0x11, 0, 0x00, 1, 120,                    // SLPOUT
    0x29, 0, 0x00, 1, 20,                     // DISPON
};

constexpr uint8_t kSt7735Init[] = {
    0x01, 0, 0x00, 1, 150,                    // SWRESET
    0x11, 0, 0x00, 1, 120,                    // SLPOUT
    0xB1, 3, 0x01, 0x2C, 0x2D,                // FRMCTR1
    0xB2, 3, 0x01, 0x2C, 0x2D,                // FRMCTR2
    0xB3, 6, 0x01, 0x2C, 0x2D, 0x01, 0x2C, 0x2D,  // FRMCTR3
    0xB4, 1, 0x07,                            // INVCTR: no inversion
    0xC0, 3, 0xA2, 0x02, 0x84,                // PWCTR1
    0xC1, 1, 0xC5,                            // PWCTR2
    0xC2, 2, 0x0A, 0x00,                      // PWCTR3
    0xC3, 2, 0x8A, 0x2A,                      // PWCTR4
    0xC4, 2, 0x8A, 0xEE,                      // PWCTR5
    0xC5, 1, 0x0E,                            // VMCTR1
    0x20, 0,                                  // INVOFF
    0x3A, 1, 0x55,                            // COLMOD
    0x13, 0, 0x00, 1, 10,                     // NORON
    0x29, 0, 0x00, 1, 100,                    // DISPON
};

constexpr uint8_t kGc9a01Init[] = {
    0xFE, 0,                                  // inter register enable 1
    0xEF, 0,                                  // inter register enable 2
    0xB6, 2, 0x00, 0x00,                      // display function control
    0x3A, 1, 0x55,                            // COLMOD
    0xC3, 1, 0x13,                            // VREG1A
    0xC4, 1, 0x13,                            // VREG1B
    0xC9, 1, 0x22,                            // VREG2A
    0x35, 1, 0x00,                            // TEON, V-blank only
    0x21, 0,                                  // INVON (IPS)
    0x11, 0, 0x00, 1, 120,                    // SLPOUT
    0x29, 0, 0x00, 1, 20,                     // DISPON
};

}  // namespace

// ST7789: tRW >= 10 us, tRT <= 120 ms (reset cancel while in sleep out).
const DcsPanelDesc kSt7789_240x240 = {
    "st7789-240x240", 240, 320, 0, 0, 240, 240, 0x00, init_seq(kSt7789Init), 20, 120, 62500000};
const DcsPanelDesc kSt7789_240x320 = {
    "st7789-240x320", 240, 320, 0, 0, 240, 320, 0x00, init_seq(kSt7789Init), 20, 120, 62500000};
// ILI9341 modules are mounted mirrored in X and have BGR glass.
const DcsPanelDesc kIli9341_240x320 = {
    "ili9341-240x320", 240, 320, 0, 0, 240, 320, dcs::MADCTL_MX | dcs::MADCTL_BGR,
    init_seq(kIli9341Init), 20, 120, 40000000};
// ST7735R "green tab" 1.8": glass mounted turned by 180 degrees, BGR.
const DcsPanelDesc kSt7735_128x160 = {
    "st7735-128x160", 132, 162, 2, 1, 128, 160,
    dcs::MADCTL_MX | dcs::MADCTL_MY | dcs::MADCTL_BGR, init_seq(kSt7735Init), 20, 120, 15000000};
const DcsPanelDesc kGc9a01_240x240 = {
    "gc9a01-240x240", 240, 240, 0, 0, 240, 240, dcs::MADCTL_MX | dcs::MADCTL_BGR,
    init_seq(kGc9a01Init), 20, 120, 50000000};

namespace {
bool same_name(const char* a, const char* b) {
  while (*a != 0 && *a == *b) { ++a; ++b; }
  return *a == *b;
}
}  // namespace

const DcsPanelDesc* find_dcs_panel(const char* name) {
  const DcsPanelDesc* all[] = {&kSt7789_240x240, &kSt7789_240x320, &kIli9341_240x320,
                               &kSt7735_128x160, &kGc9a01_240x240};
  for (const DcsPanelDesc* d : all) {
    if (same_name(d->name, name)) return d;
  }
  return nullptr;
}

}  // namespace fixel::display
