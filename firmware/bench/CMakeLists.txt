# The benchmark harness on mps2 (M0 code on the AN385 model, M3 on AN385, M4 on
# AN386): instructions per frame and per lighting evaluation with -icount shift=0.
fixel_firmware(bench BOARD mps2 SOURCES bench.cpp SCENES s1_sphere)
# RV32IMC on QEMU's riscv32 virt, counted with instret (1 instruction per tick).
fixel_firmware(bench BOARD riscv_virt SOURCES bench.cpp SCENES s1_sphere)
