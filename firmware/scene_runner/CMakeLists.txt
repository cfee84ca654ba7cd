# The scene runner behind fixel-sim estimate: reads a serialized scene through semihosting
# at run time (any scene file, not a baked one) and counts one frame's instructions.
# mps2 (M0 code on the AN385 model, M3 on AN385, M4 on AN386) and RV32IMC on riscv32 virt.
fixel_firmware(scene_runner BOARD mps2 SOURCES scene_runner.cpp ${FIXEL_FW_DIR}/common/scene_blob.cpp)
fixel_firmware(scene_runner BOARD riscv_virt SOURCES scene_runner.cpp ${FIXEL_FW_DIR}/common/scene_blob.cpp)
