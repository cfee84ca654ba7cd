# Validates SysTick-based instruction counting under `-icount shift=0` on the
# mps2 models (M0 code on the AN385 model, M3 on AN385, M4 on AN386).
fixel_firmware(icount_check BOARD mps2 SOURCES icount_check.cpp loop.S)
# The same check of the instret counter on RV32IMC (riscv32 virt), with an RV32I loop.
fixel_firmware(icount_check BOARD riscv_virt SOURCES icount_check.cpp loop_riscv.S)
