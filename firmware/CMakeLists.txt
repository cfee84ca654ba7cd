# Bare-metal applications, built only in cross builds (see cmake/toolchain-arm-none-eabi.cmake).
# Each board's firmware lives in firmware/<app>/ and its glue in boards/<board>/.
file(GLOB _fw_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d IN LISTS _fw_dirs)
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
