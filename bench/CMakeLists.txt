# Google Benchmark programs: built, not run by the tests. See docs/performance.md.
file(GLOB _mdesc_bench_parts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
list(SORT _mdesc_bench_parts)
foreach(part IN LISTS _mdesc_bench_parts)
  include(${part})
endforeach()
