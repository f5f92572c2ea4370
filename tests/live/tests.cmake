target_sources(mdesc_tests PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/loop_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/loop_steps_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/inputs_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/keyboard_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/spacenav_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ros_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/live_cli_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bag_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ros_plugin_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/recognizer_engine_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/session_test.cpp)

# The loop as a process (signals, ROS nodes), with a trivial engine.
add_executable(mdesc_live_harness ${CMAKE_CURRENT_LIST_DIR}/live_harness.cpp)
target_link_libraries(mdesc_live_harness PRIVATE mdesc::live nlohmann_json::nlohmann_json
                      mdesc_warnings)
add_dependencies(mdesc_tests mdesc_live_harness)
target_compile_definitions(mdesc_tests PRIVATE
  MDESC_LIVE_HARNESS="$<TARGET_FILE:mdesc_live_harness>")

# A stand-in kinova-ros driver, built when the ROS backend is.
if(TARGET mdesc_kinova_msgs)
  add_executable(mdesc_fake_jaco_driver ${CMAKE_CURRENT_LIST_DIR}/fake_jaco_driver.cpp)
  target_link_libraries(mdesc_fake_jaco_driver PRIVATE mdesc_kinova_msgs)
  set_target_properties(mdesc_fake_jaco_driver PROPERTIES CXX_STANDARD 17)  # see src/live
  add_dependencies(mdesc_tests mdesc_fake_jaco_driver)
  target_compile_definitions(mdesc_tests PRIVATE
    MDESC_FAKE_JACO_DRIVER="$<TARGET_FILE:mdesc_fake_jaco_driver>")
endif()
