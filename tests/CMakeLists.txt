# Catch2 tests. Every tests/<label>/<name>.cpp is one executable, and every
# Catch2 case in it is its own CTest test (catch_discover_tests) carrying the
# directory's label, so `ctest -L unit` picks a group. A label directory with
# its own CMakeLists.txt (qemu, fuzz, packaging, rp2040) registers its tests itself.
add_library(fixel_test_main STATIC support/catch_main.cpp support/catch_pch.cpp)
target_compile_definitions(fixel_test_main PUBLIC FIXEL_CATCH2_MAJOR=${FIXEL_CATCH2_MAJOR})
target_include_directories(fixel_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
if(FIXEL_CATCH2_MAJOR EQUAL 3)
  target_link_libraries(fixel_test_main PUBLIC Catch2::Catch2WithMain)
else()
  target_link_libraries(fixel_test_main PUBLIC Catch2::Catch2)
endif()
target_compile_definitions(fixel_test_main PUBLIC
  FIXEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FIXEL_BINARY_DIR="${PROJECT_BINARY_DIR}")
# Catch2 v2 is one 17k-line header: compile it once as a precompiled header
# and reuse it in every test executable (same flags), which roughly halves the
# suite's build time on 2 cores.
target_compile_options(fixel_test_main PRIVATE ${FIXEL_HOST_FLAGS})
target_precompile_headers(fixel_test_main PRIVATE support/fixel_catch.hpp)
# catch_main.cpp must see CATCH_CONFIG_MAIN before Catch2 itself.
# GCC 12 at -O1 + ASan also reports a false -Wmaybe-uninitialized inside
# Catch2's own run code there.
set_source_files_properties(support/catch_main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON
                            COMPILE_OPTIONS $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)

get_property(FIXEL_BOARD_LIBS GLOBAL PROPERTY FIXEL_BOARD_LIBS)

foreach(label unit accuracy image driver qemu fuzz packaging rp2040 bake config)
  set(dir ${CMAKE_CURRENT_SOURCE_DIR}/${label})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${label})
    continue()
  endif()
  file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
  foreach(src IN LISTS srcs)
    get_filename_component(stem ${src} NAME_WE)
    set(exe test_${label}_${stem})
    add_executable(${exe} ${src})
    target_compile_options(${exe} PRIVATE ${FIXEL_HOST_FLAGS})
    target_precompile_headers(${exe} REUSE_FROM fixel_test_main)
    target_link_libraries(${exe} PRIVATE fixel_test_main fixel::core fixel::fixel_reference
                          fixel::fixel_host fixel::fixel_devsim fixel::fixel_sim_cli
                          ${FIXEL_BOARD_LIBS})
    catch_discover_tests(${exe}
      TEST_PREFIX "${label}.${stem}: "
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
      PROPERTIES LABELS ${label} TIMEOUT 300)
  endforeach()
endforeach()

# Real-kernel tests that need the simulators (not Catch2: they report "not run" themselves).
add_subdirectory(driver/vm)

# The version the CMake package carries is the one the library reports.
if(TARGET test_unit_version)
  target_compile_definitions(test_unit_version PRIVATE FIXEL_PROJECT_VERSION="${PROJECT_VERSION}")
endif()

# fixel-show's command line is tested on the built program itself.
if(TARGET test_driver_show_cli AND TARGET fixel-show)
  add_dependencies(test_driver_show_cli fixel-show)
  target_compile_definitions(test_driver_show_cli PRIVATE FIXEL_SHOW_EXE="$<TARGET_FILE:fixel-show>")
endif()

# unit.layers: every #include of core/, boards/ and host_sim's lower layers points down
# (cmake/check-layers.cmake), and fixel_host's link closure holds no transport.
function(fixel_link_closure target out)
  set(seen "")
  set(todo ${target})
  while(todo)
    list(POP_FRONT todo t)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" t "${t}")
    if(t IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${t})
    if(TARGET ${t})
      get_target_property(_aliased ${t} ALIASED_TARGET)
      if(_aliased)
        list(APPEND todo ${_aliased})
        continue()
      endif()
      get_target_property(_type ${t} TYPE)
      set(_props INTERFACE_LINK_LIBRARIES)
      if(NOT _type STREQUAL "INTERFACE_LIBRARY")
        list(APPEND _props LINK_LIBRARIES)
      endif()
      foreach(p IN LISTS _props)
        get_target_property(_libs ${t} ${p})
        if(_libs)
          list(APPEND todo ${_libs})
        endif()
      endforeach()
    endif()
  endwhile()
  set(${out} "${seen}" PARENT_SCOPE)
endfunction()
fixel_link_closure(fixel_host _fixel_host_links)
add_test(NAME unit.layers
         COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} "-DHOST_LINKS=${_fixel_host_links}"
                 -P ${PROJECT_SOURCE_DIR}/cmake/check-layers.cmake)
set_tests_properties(unit.layers PROPERTIES LABELS unit)

# fixel-bake is tested on the built program itself.
if(TARGET test_unit_hostsim_bake AND TARGET fixel-bake)
  add_dependencies(test_unit_hostsim_bake fixel-bake)
  target_compile_definitions(test_unit_hostsim_bake PRIVATE FIXEL_BAKE_EXE="$<TARGET_FILE:fixel-bake>")
endif()
