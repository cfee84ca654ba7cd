// boards/fbdev/fb_device.hpp - opening /dev/fbN for real.
//
// Owns: open (absent / permission denied reported as such), the
// FBIOGET_VSCREENINFO and FBIOGET_FSCREENINFO ioctls, mmap of the whole
// smem_len, and taking the console off the screen (KD_GRAPHICS on the
// active VT, so fbcon's cursor and text do not draw over the frame).
#pragma once
#include <memory>
#include <string>

#include "fbdev/fb_panel.hpp"
#include "fixel/display/bus.hpp"

namespace fixel::boards {

class FbDevice {
 public:
  // nullptr with *status and *why set on failure.
  static std::unique_ptr<FbDevice> open(const std::string& path, display::BusStatus* status, std::string* why);
  ~FbDevice();
  FbDevice(const FbDevice&) = delete;
  FbDevice& operator=(const FbDevice&) = delete;
  const FbGeometry& geometry() const { return g_; }
  uint8_t* memory() const { return mem_; }
  size_t size() const { return size_; }
  // Puts the VT into graphics mode (best effort; false when there is no VT).
  bool hide_console();

 private:
  FbDevice() = default;
  int fd_ = -1, tty_ = -1;
  uint8_t* mem_ = nullptr;
  size_t size_ = 0;
  FbGeometry g_;
};

}  // namespace fixel::boards
