target_sources(mdesc_tests PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/geometry_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/attribute_json_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cost_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/motion_table_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cost_plan_test.cpp)
target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/man_page_test.cpp)
