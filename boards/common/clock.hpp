// boards/common/clock.hpp - time for host transports.
//
// Owns: the Clock seam. SteadyClock sleeps for real (a panel's reset and
// sleep-out delays); VirtualClock only advances a counter, so a transport
// driving a device simulator runs at full speed and the simulator still sees
// the delays (it reads now_us()).
#pragma once
#include <cstdint>

namespace fixel::boards {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual void sleep_us(uint32_t us) = 0;
  virtual uint64_t now_us() const = 0;
};

class SteadyClock final : public Clock {
 public:
  void sleep_us(uint32_t us) override;
  uint64_t now_us() const override;
};

class VirtualClock final : public Clock {
 public:
  void sleep_us(uint32_t us) override { t_ += us; }
  uint64_t now_us() const override { return t_; }
  void advance(uint64_t us) { t_ += us; }

 private:
  uint64_t t_ = 0;
};

}  // namespace fixel::boards
