target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/world_test.cpp
                   ${CMAKE_CURRENT_LIST_DIR}/embedded_geometry_test.cpp)
