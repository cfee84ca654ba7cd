# Install rules of fixel::core (included by core/CMakeLists.txt): the headers, the static
# archive, a CMake package (find_package(fixel CONFIG) -> fixel::core, via install(EXPORT))
# and a pkg-config file (fixel-core.pc). Both are relocatable: they locate the prefix from
# their own path, so `cmake --install <build> --prefix <any dir>` works.
#
# On by default where fixel (or core/ alone) is the top-level project; a project that pulls
# the core in with add_subdirectory/FetchContent opts in with FIXEL_INSTALL=ON.
get_filename_component(_fixel_root ${CMAKE_CURRENT_LIST_DIR}/.. ABSOLUTE)
if(CMAKE_SOURCE_DIR STREQUAL _fixel_root OR CMAKE_SOURCE_DIR STREQUAL "${_fixel_root}/core")
  set(_fixel_install_default ON)
else()
  set(_fixel_install_default OFF)
endif()
option(FIXEL_INSTALL "Generate the install rules of fixel::core" ${_fixel_install_default})
if(NOT FIXEL_INSTALL)
  return()
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(_fixel_cmake_dest ${CMAKE_INSTALL_LIBDIR}/cmake/fixel)
set(_fixel_pc_dest ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

install(TARGETS fixel_core EXPORT fixelTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${_fixel_root}/core/include/fixel DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp")
install(EXPORT fixelTargets NAMESPACE fixel:: FILE fixelTargets.cmake DESTINATION ${_fixel_cmake_dest})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/fixelConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/fixelConfig.cmake INSTALL_DESTINATION ${_fixel_cmake_dest})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/fixelConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fixelConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/fixelConfigVersion.cmake
  DESTINATION ${_fixel_cmake_dest})

# pkg-config: the prefix relative to the .pc file's own directory (${pcfiledir}).
file(RELATIVE_PATH FIXEL_PC_PREFIX_FROM_PCDIR /prefix/${_fixel_pc_dest} /prefix)
string(REGEX REPLACE "/$" "" FIXEL_PC_PREFIX_FROM_PCDIR "${FIXEL_PC_PREFIX_FROM_PCDIR}")
configure_file(${CMAKE_CURRENT_LIST_DIR}/fixel-core.pc.in ${CMAKE_CURRENT_BINARY_DIR}/fixel-core.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fixel-core.pc DESTINATION ${_fixel_pc_dest})
