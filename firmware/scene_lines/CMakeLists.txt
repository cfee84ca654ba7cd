# micro:bit (Cortex-M0, 16 KiB RAM): S1 at 240x240 RGB565, Gouraud and Phong,
# each finished line sent over semihosting; proves the RAM budget.
fixel_firmware(lines_scene BOARD microbit SOURCES lines_scene.cpp SCENES s1_sphere)
# The same app as M0 code on the mps2-an385 model, with RAM to spare (see lines_scene.cpp).
if(FIXEL_ARM_CPU STREQUAL "cortex-m0")
  fixel_firmware(lines_scene_mps2 BOARD mps2 SOURCES lines_scene.cpp SCENES s1_sphere)
endif()
# The same app as RV32IMC code on QEMU's riscv32 virt, with the micro:bit's arena and settings.
fixel_firmware(lines_scene BOARD riscv_virt SOURCES lines_scene.cpp SCENES s1_sphere)
