# The benchmark harness on mps2 (M0 code on the AN385 model, M3 on AN385, M4 on
# AN386): instructions per frame and per lighting evaluation with -icount shift=0.
fixel_firmware(bench BOARD mps2 SOURCES bench.cpp SCENES s1_sphere)
