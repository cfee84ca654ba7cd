#include "fbdev/fb_device.hpp"

#include <fcntl.h>
#include <linux/fb.h>
#include <linux/kd.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace fixel::boards {

using display::BusStatus;

std::unique_ptr<FbDevice> FbDevice::open(const std::string& path, BusStatus* status, std::string* why) {
  std::unique_ptr<FbDevice> d(new FbDevice);
  d->fd_ = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (d->fd_ < 0) {
    const int e = errno;
    *status = e == ENOENT || e == ENXIO || e == ENODEV ? BusStatus::absent
              : e == EACCES || e == EPERM              ? BusStatus::permission
                                                       : BusStatus::io;
    *why = path + ": " + std::strerror(e) + (e == EACCES ? " (add the user to the video group)" : "");
    return nullptr;
  }
  fb_var_screeninfo v;
  fb_fix_screeninfo f;
  if (::ioctl(d->fd_, FBIOGET_VSCREENINFO, &v) < 0 || ::ioctl(d->fd_, FBIOGET_FSCREENINFO, &f) < 0) {
    *status = BusStatus::io;
    *why = path + ": screen info ioctl: " + std::strerror(errno);
    return nullptr;
  }
  d->g_.xres = v.xres;
  d->g_.yres = v.yres;
  d->g_.bits_per_pixel = v.bits_per_pixel;
  d->g_.line_length = f.line_length;
  d->g_.red_offset = v.red.offset;
  d->g_.red_length = v.red.length;
  d->g_.green_offset = v.green.offset;
  d->g_.green_length = v.green.length;
  d->g_.blue_offset = v.blue.offset;
  d->g_.blue_length = v.blue.length;
  d->size_ = f.smem_len;
  void* m = ::mmap(nullptr, d->size_, PROT_READ | PROT_WRITE, MAP_SHARED, d->fd_, 0);
  if (m == MAP_FAILED) {
    *status = BusStatus::io;
    *why = path + ": mmap of " + std::to_string(d->size_) + " bytes: " + std::strerror(errno);
    return nullptr;
  }
  d->mem_ = static_cast<uint8_t*>(m);
  *status = BusStatus::ok;
  return d;
}

bool FbDevice::hide_console() {
  for (const char* t : {"/dev/tty0", "/dev/tty1", "/dev/console"}) {
    tty_ = ::open(t, O_RDWR | O_CLOEXEC);
    if (tty_ >= 0 && ::ioctl(tty_, KDSETMODE, KD_GRAPHICS) == 0) return true;
    if (tty_ >= 0) ::close(tty_);
    tty_ = -1;
  }
  return false;
}

FbDevice::~FbDevice() {
  if (mem_) ::munmap(mem_, size_);
  if (fd_ >= 0) ::close(fd_);
  if (tty_ >= 0) {
    ::ioctl(tty_, KDSETMODE, KD_TEXT);
    ::close(tty_);
  }
}

}  // namespace fixel::boards
