# Sets FIXEL_VERSION ("major.minor.patch") from core/include/fixel/version.hpp, the one
# place the version is written. Included before project() by the top level and by core/.
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/../core/include/fixel/version.hpp" _fixel_version_lines
     REGEX "^#define FIXEL_VERSION_(MAJOR|MINOR|PATCH) [0-9]+$")
foreach(_part MAJOR MINOR PATCH)
  string(REGEX MATCH "FIXEL_VERSION_${_part} ([0-9]+)" _m "${_fixel_version_lines}")
  if(NOT _m)
    message(FATAL_ERROR "core/include/fixel/version.hpp: FIXEL_VERSION_${_part} not found")
  endif()
  set(_fixel_version_${_part} ${CMAKE_MATCH_1})
endforeach()
set(FIXEL_VERSION "${_fixel_version_MAJOR}.${_fixel_version_MINOR}.${_fixel_version_PATCH}")
