// boards/ft232h/mpsse.hpp - FTDI MPSSE facts and command encoding (FTDI AN_108,
// AN_135; FT232H datasheet).
//
// Owns: the FTDI vendor requests used to enter MPSSE mode, the MPSSE opcodes
// fixel sends, the clock divisor for a requested SCK, and the pin numbering
// (0..7 = ADBUS0..7 via opcode 0x80, 8..15 = ACBUS0..7 via 0x82). In MPSSE
// SPI, ADBUS0 = SCK, ADBUS1 = MOSI (DO), ADBUS2 = MISO (DI), ADBUS3 = CS.
#pragma once
#include <cstdint>
#include <vector>

namespace fixel::boards::mpsse {

// FTDI vendor control requests (bmRequestType 0x40, wIndex = interface + 1).
constexpr uint8_t SIO_RESET = 0x00;             // wValue 0 reset, 1 purge RX, 2 purge TX
constexpr uint8_t SIO_SET_LATENCY_TIMER = 0x09; // wValue = ms
constexpr uint8_t SIO_SET_BITMODE = 0x0B;       // wValue = mode << 8 | direction mask
constexpr uint16_t BITMODE_RESET = 0x0000;
constexpr uint16_t BITMODE_MPSSE = 0x0200;
constexpr uint8_t kEpOut = 0x02, kEpIn = 0x81;  // interface A

// MPSSE opcodes.
constexpr uint8_t BYTES_OUT_FALLING_MSB = 0x11;  // SPI mode 0: change on falling, sample on rising
constexpr uint8_t SET_LOW_BYTE = 0x80;           // value, direction of ADBUS
constexpr uint8_t SET_HIGH_BYTE = 0x82;          // value, direction of ACBUS
constexpr uint8_t LOOPBACK_OFF = 0x85;
constexpr uint8_t SET_DIVISOR = 0x86;            // low, high
constexpr uint8_t SEND_IMMEDIATE = 0x87;
constexpr uint8_t DIV5_OFF = 0x8A;               // 60 MHz master clock
constexpr uint8_t DIV5_ON = 0x8B;                // 12 MHz master clock
constexpr uint8_t THREE_PHASE_OFF = 0x8D;
constexpr uint8_t ADAPTIVE_OFF = 0x97;
constexpr uint8_t BAD_COMMAND = 0xAA;            // answered with 0xFA, 0xAA (sync check)
constexpr uint8_t BAD_COMMAND_REPLY = 0xFA;

constexpr uint32_t kMaxBytesPerCommand = 65536;  // length field is n - 1 in 16 bits
constexpr int kPinSck = 0, kPinMosi = 1, kPinMiso = 2, kPinCs = 3;

// SCK = 60 MHz / ((1 + divisor) * 2) with divide-by-5 off: the smallest
// divisor whose clock does not exceed `hz` (so 30 MHz -> 0, 10 MHz -> 2).
uint16_t divisor_for(uint32_t hz);
uint32_t sck_hz(uint16_t divisor);

}  // namespace fixel::boards::mpsse
