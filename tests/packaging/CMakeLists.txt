# Packaging tests (label packaging): fixel's core as firmware projects adopt it. Each case
# of run-case.sh builds a consumer in <build>/packaging/<case>/ and compares its frame
# with fixel_cube_reference, the host render of the same scene (examples/consumers/common)
# by this build:
#   release-install   plain -O3 Release of the top level with FIXEL_CORE_ONLY (no
#                     FIXEL_WERROR, no warning allowed), cmake --install into a prefix
#   install-core      core/ alone, cmake --install into a second prefix
#   add-subdirectory  add_subdirectory(<fixel>/core)
#   fetch-content     FetchContent_Declare(fixel SOURCE_DIR <fixel>) (core only, no host deps)
#   find-package      find_package(fixel CONFIG) on the release-install prefix
#   pkg-config        pkg-config --cflags --libs fixel-core + a plain Makefile (install-core prefix)
#   clang             the core and a consumer with clang++, -Wconversion ... -Werror
#   m4f-qemu          the hard-float cortex-m4f sub-build installed, linked into a
#                     Cortex-M4F image (examples/m4f-baremetal) and run on QEMU mps2-an386
# ccache is used when present, so a rerun rebuilds little.
set(_examples ${PROJECT_SOURCE_DIR}/examples)
add_executable(fixel_cube_reference ${_examples}/consumers/common/main.cpp)
target_include_directories(fixel_cube_reference PRIVATE ${_examples}/consumers/common)
target_compile_options(fixel_cube_reference PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(fixel_cube_reference PRIVATE fixel::core)

find_program(FIXEL_CCACHE ccache)
set(_ccache "")
if(FIXEL_CCACHE)
  set(_ccache ${FIXEL_CCACHE})
endif()

# fixel_packaging_test(<case> [SETUP <fixture>] [REQUIRES <fixture>] [ENV <VAR=value>...])
function(fixel_packaging_test name)
  cmake_parse_arguments(A "" "SETUP;REQUIRES" "ENV" ${ARGN})
  add_test(NAME packaging.${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run-case.sh ${name})
  set_tests_properties(packaging.${name} PROPERTIES LABELS packaging TIMEOUT 300 SKIP_RETURN_CODE 77
    ENVIRONMENT "FIXEL_ROOT=${PROJECT_SOURCE_DIR};SCRATCH=${CMAKE_BINARY_DIR}/packaging;REFERENCE=$<TARGET_FILE:fixel_cube_reference>;GENERATOR=${CMAKE_GENERATOR};HOST_CXX=${CMAKE_CXX_COMPILER};CCACHE=${_ccache};${A_ENV}")
  if(A_SETUP)
    set_tests_properties(packaging.${name} PROPERTIES FIXTURES_SETUP ${A_SETUP})
  endif()
  if(A_REQUIRES)
    set_tests_properties(packaging.${name} PROPERTIES FIXTURES_REQUIRED ${A_REQUIRES})
  endif()
endfunction()

fixel_packaging_test(release-install SETUP fixel_prefix_top)
fixel_packaging_test(install-core SETUP fixel_prefix_core)
fixel_packaging_test(add-subdirectory)
fixel_packaging_test(fetch-content)
fixel_packaging_test(find-package REQUIRES fixel_prefix_top)
fixel_packaging_test(pkg-config REQUIRES fixel_prefix_core)
fixel_packaging_test(clang)
# Not run (77) without the ARM toolchain, qemu-system-arm or the ARM sub-builds.
set(_m4f_build "")
if(TARGET fixel_arm_cortex-m4f)
  set(_m4f_build ${FIXEL_ARM_BUILD_DIR_cortex-m4f})
endif()
fixel_packaging_test(m4f-qemu ENV "ARM_M4F_BUILD=${_m4f_build}")
