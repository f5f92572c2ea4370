# One test binary (one link, one gtest_discover_tests); each tests/<module>/tests.cmake adds its sources.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(mdesc_tests)
# src/ for the tests of module-private headers (sema/typed_list.hpp).
target_include_directories(mdesc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
get_property(_mdesc_modules GLOBAL PROPERTY MDESC_MODULES)
target_link_libraries(mdesc_tests PRIVATE ${_mdesc_modules} mdesc_cli_impl GTest::gtest_main
                      GTest::gmock mdesc_warnings)
# Tests find the repository, the built binary and (optionally) the shared corpus.
target_compile_definitions(mdesc_tests PRIVATE
  MDESC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MDESC_BINARY="$<TARGET_FILE:mdesc>")
add_dependencies(mdesc_tests mdesc)

file(GLOB _mdesc_test_parts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/tests.cmake)
list(SORT _mdesc_test_parts)
foreach(part IN LISTS _mdesc_test_parts)
  include(${part})
endforeach()

# The ROS end-to-end tests hold the live loop to 100 Hz +- 2 at the driver: beside another
# test on a 2-core machine they measure the neighbour, not mdesc (97 Hz under ctest -j2 while the
# recognition study ran). They run as one ctest test, alone; everything else is discovered.
gtest_discover_tests(mdesc_tests
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  TEST_FILTER "-LiveRosEndToEnd.*"
  PROPERTIES ENVIRONMENT "NO_COLOR=1;TERM=dumb"
  DISCOVERY_TIMEOUT 60)
add_test(NAME LiveRosEndToEnd COMMAND mdesc_tests --gtest_filter=LiveRosEndToEnd.*
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(LiveRosEndToEnd PROPERTIES ENVIRONMENT "NO_COLOR=1;TERM=dumb" RUN_SERIAL TRUE
                                                TIMEOUT 300)
