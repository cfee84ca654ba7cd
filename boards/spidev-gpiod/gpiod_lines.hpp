// boards/spidev-gpiod/gpiod_lines.hpp - the real GpioPort: libgpiod.
//
// Owns: requesting the D/C, reset and backlight lines of one gpiochip as
// outputs, with the libgpiod API found at build time: v1 (Debian 12's 1.6:
// gpiod_chip_open_lookup / gpiod_line_request_output) or v2 (2.x:
// gpiod_chip_request_lines with line settings). FIXEL_GPIOD_API says which.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "spidev-gpiod/spidev_bus.hpp"

namespace fixel::boards {

#if defined(FIXEL_WITH_GPIOD)
// `chip` is a name ("gpiochip0") or a path ("/dev/gpiochip0"). nullptr with
// *why set when the chip or a line cannot be had.
std::unique_ptr<GpioPort> open_gpiod_lines(const std::string& chip, const std::vector<int>& lines,
                                           std::string* why);
#endif

}  // namespace fixel::boards
