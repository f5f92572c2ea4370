# mdesc_add_module(NAME SOURCES a.cpp ... DEPS mdesc::x ... [PUBLIC_DEPS ...])
# One static library per pipeline stage, aliased mdesc::NAME, headers in include/mdesc/NAME.
function(mdesc_add_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS;PUBLIC_DEPS" ${ARGN})
  add_library(mdesc_${name} STATIC ${M_SOURCES})
  add_library(mdesc::${name} ALIAS mdesc_${name})
  set_target_properties(mdesc_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(mdesc_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  # The warnings target is for building mdesc only: BUILD_INTERFACE keeps it out of the export.
  target_link_libraries(mdesc_${name} PUBLIC ${M_PUBLIC_DEPS} ${M_DEPS}
                        PRIVATE $<BUILD_INTERFACE:mdesc_warnings>)
  set_property(GLOBAL APPEND PROPERTY MDESC_MODULES mdesc_${name})
endfunction()
