// boards/spidev-gpiod/linux_spidev.hpp - the real SpiPort: /dev/spidevB.C.
//
// Owns: open (with a clear error for absent / permission denied), the
// SPI_IOC_WR_MODE / BITS_PER_WORD / MAX_SPEED_HZ ioctls and one-transfer
// SPI_IOC_MESSAGE calls with a per-transfer speed.
#pragma once
#include <memory>
#include <string>

#include "spidev-gpiod/spidev_bus.hpp"

namespace fixel::boards {

// nullptr with *err = errno (and *why a sentence) when the device cannot be opened.
std::unique_ptr<SpiPort> open_linux_spidev(const std::string& path, int* err, std::string* why);

}  // namespace fixel::boards
