# The core built with every fixel/config.hpp option off (the minimal configuration of the
# cortex-m0-min sub-build and more), and a test that each compiled-out feature is refused with
# its FrameLimit. A core of its own: the options change types (LightingEnv), so nothing else
# (host_sim, the reference) may link with it.
include(${PROJECT_SOURCE_DIR}/cmake/FixelConfigMinimal.cmake)
get_target_property(_core_srcs fixel_core SOURCES)
list(FILTER _core_srcs INCLUDE REGEX "\\.cpp$")
add_library(fixel_core_minimal STATIC ${_core_srcs})
target_include_directories(fixel_core_minimal PUBLIC ${PROJECT_SOURCE_DIR}/core/include)
target_compile_features(fixel_core_minimal PUBLIC cxx_std_17)
target_compile_options(fixel_core_minimal PRIVATE ${FIXEL_CORE_FLAGS})
target_compile_definitions(fixel_core_minimal PUBLIC ${FIXEL_CONFIG_MINIMAL})

add_executable(test_config_minimal_refusals minimal_refusals.cpp)
target_compile_options(test_config_minimal_refusals PRIVATE ${FIXEL_HOST_FLAGS})
target_link_libraries(test_config_minimal_refusals PRIVATE fixel_test_main fixel_core_minimal)
catch_discover_tests(test_config_minimal_refusals
  TEST_PREFIX "unit.config_minimal: "
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  PROPERTIES LABELS unit TIMEOUT 60)
