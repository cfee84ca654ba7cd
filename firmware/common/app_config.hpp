// Settings of the scene apps that their host-side checks (tests/qemu/) must
// use too, in one place so the two cannot drift apart.
#pragma once
#include <stdint.h>

namespace fw::app {
// Largest number of triangles overlapping one row (renderer active list), for the host-side
// renders of tests/qemu and the bench. The scene apps take theirs from the generated
// header's kLimits (fixel-scenegen, limits_for); the frame is the same at any max_active
// (crowded rows are rendered in groups), so the two need not agree.
constexpr uint16_t kOledMaxActive = 64;    // lm3s6965evb, oled-sphere
constexpr uint16_t kLcdMaxActive = 128;    // versatilepb, lcd-scene
constexpr uint16_t kLinesMaxActive = 44;   // micro:bit, S1: active_peak is 42 (141 bytes a slot)
constexpr uint16_t kBenchMaxActive = 128;  // mps2, S1
// Triangles collected per pass over S1's triangle list on the micro:bit (2 bytes each; the
// compact cache culls at activation, so about 2200 qualify: three passes).
constexpr uint16_t kLinesMaxPending = 768;
}  // namespace fw::app
