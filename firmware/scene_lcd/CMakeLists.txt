# versatilepb: full-frame rendering into the RGB565 frame buffer the PL110 scans out.
fixel_firmware(lcd_scene BOARD versatilepb SOURCES lcd_scene.cpp SCENES lcd_scene)
