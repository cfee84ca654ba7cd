# FIXEL_CONFIG_MINIMAL: the minimal configuration of fixel/config.hpp (Gouraud only, RGB565
# only, one light, the fast lighting path alone, no clipping, no band sets, no crowded-row
# path, the compact screen cache only), as a NAME=VALUE list. Built by the cortex-m0-min sub-build (its size and S1 frame are
# tested, tests/qemu) and by tests/config on the host (its refusals).
set(FIXEL_CONFIG_MINIMAL FIXEL_CONFIG_SHADING_FLAT=0 FIXEL_CONFIG_SHADING_PHONG=0 FIXEL_CONFIG_FORMAT_BGR565=0
    FIXEL_CONFIG_FORMAT_RGB666=0 FIXEL_CONFIG_FORMAT_RGB888=0 FIXEL_CONFIG_FORMAT_XRGB8888=0
    FIXEL_CONFIG_FORMAT_GREY4=0 FIXEL_CONFIG_FORMAT_MONO1=0 FIXEL_CONFIG_MAX_LIGHTS=1
    FIXEL_CONFIG_GENERAL_LIGHTING=0 FIXEL_CONFIG_WORLD_LIGHTS=0 FIXEL_CONFIG_CLIPPING=0
    FIXEL_CONFIG_BAND_SPLIT=0 FIXEL_CONFIG_CROWDED_ROWS=0 FIXEL_CONFIG_XY_CACHE=0)
