# lm3s6965evb: Phong-shaded scenes rendered line by line into the SSD0323 OLED,
# one image per scene (same source, the scene picked at compile time).
foreach(scene oled_sphere oled_torus)
  fixel_firmware(${scene} BOARD lm3s6965evb SOURCES oled_scene.cpp SCENES ${scene})
  if(TARGET ${scene})
    target_compile_definitions(${scene} PRIVATE FIXEL_SCENE_HEADER="scene_${scene}.hpp" FIXEL_SCENE_NS=${scene})
  endif()
endforeach()
