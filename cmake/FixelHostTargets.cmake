# Helpers for host-side targets (host_sim, boards, tests).

# Host code: the full standard library; warnings are errors with FIXEL_WERROR=ON.
set(FIXEL_HOST_FLAGS -Wall -Wextra ${FIXEL_WERROR_FLAGS})

# fixel_glob_library(<name> <dir> [LINK <libs...>])
# A static library of every .cpp in <dir> (recursively); an INTERFACE
# library while <dir> has none yet, so that dependants always link.
function(fixel_glob_library name dir)
  cmake_parse_arguments(ARG "" "" "LINK" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(srcs)
    add_library(${name} STATIC ${srcs})
    target_include_directories(${name} PUBLIC ${dir}/..)
    target_compile_options(${name} PRIVATE ${FIXEL_HOST_FLAGS})
    target_link_libraries(${name} PUBLIC ${ARG_LINK})
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${dir}/..)
    target_link_libraries(${name} INTERFACE ${ARG_LINK})
  endif()
  add_library(fixel::${name} ALIAS ${name})
endfunction()

# Board/transport libraries register themselves here so that tests and
# fixel-sim link every one that was built.
set_property(GLOBAL PROPERTY FIXEL_BOARD_LIBS "")
function(fixel_register_board_lib name)
  set_property(GLOBAL APPEND PROPERTY FIXEL_BOARD_LIBS ${name})
endfunction()
