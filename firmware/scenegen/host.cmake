# The scene -> const C++ data generator (a host tool), and the scene data the
# firmware and the QEMU tests share. Included from cmake/FixelFirmwareBuilds.cmake
# in the host build (not a CMakeLists.txt: firmware/ apps are globbed in the
# cross builds only). The headers land in <host build>/generated/fixel_scenes/,
# which the cross sub-builds find through -DFIXEL_HOST_BINARY_DIR; the
# fixel_host_tools target makes every sub-build wait for them.
include(${CMAKE_CURRENT_LIST_DIR}/tool.cmake)

set(FIXEL_SCENE_DATA_DIR ${CMAKE_BINARY_DIR}/generated/fixel_scenes)
set(FIXEL_FW_SCENES s1-sphere oled-sphere oled-torus lcd-scene)
set(_scene_headers "")
foreach(s IN LISTS FIXEL_FW_SCENES)
  string(REPLACE "-" "_" id ${s})
  set(json ${PROJECT_SOURCE_DIR}/firmware/scenes/${s}.json)
  set(hdr ${FIXEL_SCENE_DATA_DIR}/scene_${id}.hpp)
  add_custom_command(OUTPUT ${hdr}
    COMMAND fixel-scenegen --scene ${json} --name ${id} --out ${hdr}
    DEPENDS fixel-scenegen ${json}
    COMMENT "fixel-scenegen ${s}.json -> scene_${id}.hpp"
    VERBATIM)
  list(APPEND _scene_headers ${hdr})
endforeach()
add_custom_target(fixel_scene_data DEPENDS ${_scene_headers})
add_dependencies(fixel_host_tools fixel_scene_data)
