// Shared steps of the QEMU cases: boot a display board and read its screen,
// run a guest to its semihosting exit, compare images exactly.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "cases.hpp"

namespace fixel::qemu {

// lm3s6965evb: waits for "FIXEL FRAME DONE", screendumps, decodes 128x64 levels.
// *out (optional) receives the guest's console output.
bool oled_screen(const Args& a, std::vector<uint8_t>* grey, std::string* why, std::string* out = nullptr);
// versatilepb (-m 64): the same for the PL110, decoded to RGB565.
bool lcd_screen(const Args& a, int width, int height, std::vector<uint16_t>* px, std::string* why,
                std::string* out = nullptr);
// Runs the guest to its exit; true if it exits with `want_status`. Option --qemu-args adds
// QEMU arguments (space-separated) after `extra`.
bool run_to_exit(const Args& a, const std::string& machine, const std::vector<std::string>& extra,
                 int want_status, std::string* out, std::string* why);
// "FIXEL MEM ..." present and data + bss + stack_used <= ram (or <= ram_limit when that is
// > 0: a smaller budget than the board's RAM); puts the figures in *why.
bool check_memory(const std::string& out, std::string* why, long ram_limit = 0);
std::string tail(const std::string& out);

template <class T>
bool compare_exact(const std::vector<T>& got, const std::vector<T>& want, int width, std::string* why) {
  if (got.size() != want.size()) {
    *why = "size differs";
    return false;
  }
  size_t bad = 0, first = 0;
  for (size_t i = 0; i < got.size(); ++i)
    if (got[i] != want[i] && bad++ == 0) first = i;
  if (bad) {
    *why = std::to_string(bad) + " of " + std::to_string(got.size()) + " pixels differ; first at (" +
           std::to_string(first % static_cast<size_t>(width)) + "," + std::to_string(first / static_cast<size_t>(width)) +
           "): got " + std::to_string(got[first]) + ", want " + std::to_string(want[first]);
    return false;
  }
  *why = std::to_string(got.size()) + " pixels identical";
  return true;
}

}  // namespace fixel::qemu
