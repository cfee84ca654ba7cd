# Host transports and board descriptions. Each boards/<name>/ with a
# CMakeLists.txt is a host-side part (spidev, libusb, fbdev...); MCU boards
# are built by firmware/ in the cross builds instead.
file(GLOB _board_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d IN LISTS _board_dirs)
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
