# S1 on one and on both Cortex-M33 of mps2-an521 (band_merge.hpp), counted with core 0's
# SysTick (boards/mps2/icount.cpp) under -icount shift=0, calibrated with icount_check's loop.
fixel_firmware(dual_core BOARD an521
  SOURCES dual_core.cpp ${FIXEL_FW_DIR}/icount_check/loop.S ${PROJECT_SOURCE_DIR}/boards/mps2/icount.cpp
  SCENES s1_sphere)
