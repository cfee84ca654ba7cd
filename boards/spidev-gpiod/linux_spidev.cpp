#include "spidev-gpiod/linux_spidev.hpp"

#include <fcntl.h>
#include <linux/spi/spidev.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace fixel::boards {

namespace {
class LinuxSpidev final : public SpiPort {
 public:
  explicit LinuxSpidev(int fd) : fd_(fd) {}
  ~LinuxSpidev() override { ::close(fd_); }
  int configure(uint8_t mode, uint32_t max_hz) override {
    uint8_t bits = 8;
    if (::ioctl(fd_, SPI_IOC_WR_MODE, &mode) < 0) return -errno;
    if (::ioctl(fd_, SPI_IOC_WR_BITS_PER_WORD, &bits) < 0) return -errno;
    if (::ioctl(fd_, SPI_IOC_WR_MAX_SPEED_HZ, &max_hz) < 0) return -errno;
    return 0;
  }
  int transfer(const uint8_t* tx, size_t len, uint32_t speed_hz) override {
    spi_ioc_transfer t;
    std::memset(&t, 0, sizeof t);
    t.tx_buf = reinterpret_cast<uintptr_t>(tx);
    t.len = static_cast<uint32_t>(len);
    t.speed_hz = speed_hz;
    t.bits_per_word = 8;
    const int rc = ::ioctl(fd_, SPI_IOC_MESSAGE(1), &t);
    return rc < 0 ? -errno : rc;
  }

 private:
  int fd_;
};
}  // namespace

std::unique_ptr<SpiPort> open_linux_spidev(const std::string& path, int* err, std::string* why) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) {
    *err = errno;
    *why = path + ": " + std::strerror(errno) +
           (errno == ENOENT ? " (enable SPI: dtparam=spi=on, or load spidev)" :
            errno == EACCES ? " (add the user to the spi group)" : "");
    return nullptr;
  }
  *err = 0;
  return std::make_unique<LinuxSpidev>(fd);
}

}  // namespace fixel::boards
