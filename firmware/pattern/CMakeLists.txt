# Display test patterns, one per board, proven pixel-exact by tests/qemu/
# before any rendering is involved.
fixel_firmware(oled_pattern BOARD lm3s6965evb SOURCES oled_pattern.cpp)
fixel_firmware(lcd_pattern BOARD versatilepb SOURCES lcd_pattern.cpp)
fixel_firmware(lines_pattern BOARD microbit SOURCES lines_pattern.cpp)
fixel_firmware(lines_pattern BOARD riscv_virt SOURCES lines_pattern.cpp)  # the line transport on RV32IMC
fixel_firmware(fault_probe BOARD microbit SOURCES fault_probe.cpp)
fixel_firmware(fault_probe BOARD riscv_virt SOURCES fault_probe.cpp)  # EBREAK: the RISC-V trap path
fixel_firmware(oled_panel_pattern BOARD lm3s6965evb SOURCES oled_panel_pattern.cpp)
fixel_firmware(hang_probe BOARD microbit SOURCES hang_probe.cpp)
fixel_firmware(arm_trap_probe BOARD versatilepb SOURCES arm_trap_probe.cpp)
