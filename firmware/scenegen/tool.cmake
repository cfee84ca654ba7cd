# The fixel-scenegen host tool (scene JSON -> const C++ core data). Included by
# every part of the host build that generates a scene header (firmware/scenegen/
# host.cmake, boards/fbdev), whichever of them is switched on; defined once.
if(NOT TARGET fixel-scenegen)
  add_executable(fixel-scenegen ${CMAKE_CURRENT_LIST_DIR}/scenegen.cpp ${CMAKE_CURRENT_LIST_DIR}/emit.cpp)
  target_compile_options(fixel-scenegen PRIVATE ${FIXEL_HOST_FLAGS})
  target_link_libraries(fixel-scenegen PRIVATE fixel::fixel_host fixel::core CLI11::CLI11)
endif()
