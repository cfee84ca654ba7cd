// The instruction counter of the board an app is built for, as fw::icount: counter_start(),
// counter_ticks(&wrapped) and kInstructionsPerTick. mps2 counts with SysTick (40 instructions
// a tick under -icount shift=0, boards/mps2/icount.hpp), RISC-V with the instret CSR (one a
// tick, firmware/riscv/instret.hpp). Used by the benchmark and by icount_check, which
// validates both.
#pragma once

#if FIXEL_BOARD_riscv_virt
#include "instret.hpp"
namespace fw {
namespace icount = fw::riscv;
}
#else
#include "mps2/icount.hpp"
namespace fw {
namespace icount = fw::mps2;
}
#endif
