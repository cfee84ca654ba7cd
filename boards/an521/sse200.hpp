// mps2-an521 board glue (the SSE-200 subsystem: two Cortex-M33): starting the second core and
// the cores' wait/wake instructions. Cross-only code.
//
// At reset core 1 is held (SSE-200 System Control CPUWAIT reset value 2: bit n holds CPU n).
// start_core1 writes its initial secure vector table address (INITSVTOR1) and then clears its
// CPUWAIT bit; QEMU (hw/misc/iotkit-sysctl.c) then resets core 1, which loads its stack pointer
// and entry from that table. Registers: Arm CoreLink SSE-200 TRM, System Control registers at
// 0x50021000 (secure only): INITSVTOR1 +0x114, CPUWAIT +0x118.
#pragma once
#include <stdint.h>

namespace fw::an521 {

// `vectors`: core 1's vector table (initial SP, reset entry, ...), 128-byte aligned at least.
void start_core1(const void* vectors);

// Wait for an event (WFE; QEMU yields to the other core) and signal one (SEV): the hooks of
// fixel::BandQueue.
void wait_event(void*);
void send_event(void*);

}  // namespace fw::an521
