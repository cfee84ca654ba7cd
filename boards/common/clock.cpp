#include "common/clock.hpp"

#include <chrono>
#include <thread>

namespace fixel::boards {

void SteadyClock::sleep_us(uint32_t us) { std::this_thread::sleep_for(std::chrono::microseconds(us)); }

uint64_t SteadyClock::now_us() const {
  return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                   std::chrono::steady_clock::now().time_since_epoch())
                                   .count());
}

}  // namespace fixel::boards
