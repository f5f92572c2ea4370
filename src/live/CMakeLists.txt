# Live mode: the fixed-rate loop, its inputs and arms (docs/live.md). The spacenav and ROS backends
# are built when their packages are found (scripts/deps.sh live installs them).
option(MDESC_WITH_SPACENAV "Build the spacenav input (libspnav) when found" ON)
option(MDESC_WITH_ROS "Build the ROS 1 input and arm (kinova-ros) when found" ON)

set(_live_sources
  bag.cpp command_line.cpp factory.cpp frames.cpp keyboard.cpp keyboard_input.cpp line_reader.cpp loop.cpp record.cpp shaping.cpp signal.cpp
  cycle_json.cpp cycle_text.cpp recognizer_engine.cpp session.cpp sim_arm.cpp stats.cpp stream_inputs.cpp)

find_path(MDESC_SPNAV_INCLUDE_DIR spnav.h)
find_library(MDESC_SPNAV_LIBRARY spnav)
find_path(MDESC_X11_INCLUDE_DIR X11/Xlib.h)
set(_live_spacenav OFF)
if(MDESC_WITH_SPACENAV AND MDESC_SPNAV_INCLUDE_DIR AND MDESC_SPNAV_LIBRARY AND MDESC_X11_INCLUDE_DIR)
  set(_live_spacenav ON)
  list(APPEND _live_sources spacenav_input.cpp)
endif()

mdesc_add_module(live SOURCES ${_live_sources}
  PUBLIC_DEPS Eigen3::Eigen mdesc::trace mdesc::world mdesc::recognize
  DEPS fmt::fmt nlohmann_json::nlohmann_json)

if(_live_spacenav)
  # spnav.h includes Xlib.h (libspnav is built with X11 support). The library itself is
  # dlopened by spacenav_input.cpp when a spacenav input is made, so that the X11 libraries it
  # needs are not loaded by every mdesc process.
  target_include_directories(mdesc_live PRIVATE ${MDESC_SPNAV_INCLUDE_DIR} ${MDESC_X11_INCLUDE_DIR})
  target_link_libraries(mdesc_live PRIVATE ${CMAKE_DL_LIBS})
  target_compile_definitions(mdesc_live PRIVATE MDESC_HAVE_SPACENAV
    MDESC_SPNAV_LIBRARY_PATH="${MDESC_SPNAV_LIBRARY}")
endif()
message(STATUS "mdesc live: spacenav input ${_live_spacenav}")

# ROS 1 (Debian 12's ros_comm): roscpp from pkg-config, kinova_msgs headers generated from
# msg/kinova_msgs/*.msg with gencpp at build time (kinova_msgs is not packaged in Debian).
set(_live_ros OFF)
if(MDESC_WITH_ROS)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(MDESC_ROSCPP QUIET IMPORTED_TARGET roscpp)
  endif()
  # genmsg lives in the system Python, whatever python3 comes first on PATH.
  find_program(MDESC_ROS_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
  find_file(MDESC_GENCPP gen_cpp.py PATHS /usr/lib/gencpp NO_DEFAULT_PATH)
  find_path(MDESC_GENCPP_TEMPLATES msg.h.template PATHS /usr/share/gencpp NO_DEFAULT_PATH)
  find_path(MDESC_GEOMETRY_MSGS_INCLUDE_DIR geometry_msgs/PoseStamped.h)
  if(MDESC_ROSCPP_FOUND AND MDESC_ROS_PYTHON AND MDESC_GENCPP AND MDESC_GENCPP_TEMPLATES
     AND MDESC_GEOMETRY_MSGS_INCLUDE_DIR)
    set(_live_ros ON)
  endif()
endif()

# Bag recording (--record-bag) with rosbag_storage, in ROS builds (in the ROS plugin). Debian 12's rosbag_storage.pc
# requires a pluginlib .pc that does not exist (its pluginlib is ROS 2's, without one), so the
# target is assembled here: bag.h includes pluginlib/class_loader.hpp, whose headers and
# libraries are those of class_loader, rcpputils, rcutils, ament_index_cpp and tinyxml2.
set(_live_rosbag OFF)
if(_live_ros)
  find_path(MDESC_ROSBAG_INCLUDE_DIR rosbag/bag.h)
  set(_rosbag_include_dirs ${MDESC_ROSBAG_INCLUDE_DIR})
  foreach(part pluginlib class_loader rcpputils rcutils ament_index_cpp)
    find_path(MDESC_ROSBAG_${part}_INCLUDE_DIR ${part} PATHS /usr/include/${part} NO_DEFAULT_PATH)
    list(APPEND _rosbag_include_dirs ${MDESC_ROSBAG_${part}_INCLUDE_DIR})
  endforeach()
  set(_rosbag_libraries)
  foreach(lib rosbag_storage roslz4 console_bridge boost_filesystem class_loader rcpputils rcutils
              ament_index_cpp tinyxml2)
    find_library(MDESC_ROSBAG_${lib}_LIBRARY ${lib})
    list(APPEND _rosbag_libraries ${MDESC_ROSBAG_${lib}_LIBRARY})
  endforeach()
  if(NOT "${_rosbag_include_dirs};${_rosbag_libraries}" MATCHES "NOTFOUND")
    set(_live_rosbag ON)
    add_library(mdesc_rosbag_storage INTERFACE)
    target_include_directories(mdesc_rosbag_storage SYSTEM INTERFACE ${_rosbag_include_dirs})
    target_link_libraries(mdesc_rosbag_storage INTERFACE ${_rosbag_libraries})
  endif()
endif()
if(_live_ros)
  set(_msg_dir ${CMAKE_CURRENT_SOURCE_DIR}/msg/kinova_msgs)
  set(_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/ros_gen)
  set(_gen_headers)
  foreach(msg PoseVelocity PoseVelocityWithFingers FingerPosition)
    add_custom_command(
      OUTPUT ${_gen_dir}/kinova_msgs/${msg}.h
      COMMAND ${MDESC_ROS_PYTHON} ${MDESC_GENCPP} ${_msg_dir}/${msg}.msg -p kinova_msgs
              -o ${_gen_dir}/kinova_msgs -e ${MDESC_GENCPP_TEMPLATES} -I kinova_msgs:${_msg_dir}
      DEPENDS ${_msg_dir}/${msg}.msg
      COMMENT "gencpp kinova_msgs/${msg}"
      VERBATIM)
    list(APPEND _gen_headers ${_gen_dir}/kinova_msgs/${msg}.h)
  endforeach()
  add_custom_target(mdesc_kinova_msgs_gen DEPENDS ${_gen_headers})
  # Headers + roscpp for everything that talks to kinova-ros (the backend, the test driver).
  add_library(mdesc_kinova_msgs INTERFACE)
  add_dependencies(mdesc_kinova_msgs mdesc_kinova_msgs_gen)
  target_include_directories(mdesc_kinova_msgs SYSTEM INTERFACE ${_gen_dir})
  target_link_libraries(mdesc_kinova_msgs INTERFACE PkgConfig::MDESC_ROSCPP)

  # The ROS plugin (src/live/ros_plugin.hpp): roscpp and rosbag_storage pull in log4cxx, boost
  # and ICU, milliseconds of every process's start-up, so they live in libmdesc_ros.so, which
  # the live module dlopens only for a ROS option. It sits in lib/mdesc/ of the build tree as of
  # an install, so that bin/mdesc finds it at ../lib/mdesc/ in both. C++17: Debian's generated
  # message headers use std::allocator<void>::rebind, gone in C++20.
  add_library(mdesc_ros MODULE ros_bridge.cpp ros_plugin_entry.cpp)
  set_target_properties(mdesc_ros PROPERTIES
    CXX_STANDARD 17 CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/mdesc)
  target_link_libraries(mdesc_ros PRIVATE mdesc_kinova_msgs mdesc_warnings)
  if(NOT MDESC_SANITIZE)  # sanitized, the runtime's symbols come from the program
    target_link_options(mdesc_ros PRIVATE -Wl,--no-undefined)
  endif()
  install(TARGETS mdesc_ros LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/mdesc)
  target_sources(mdesc_live PRIVATE ros_parts.cpp ros_plugin.cpp)
  target_link_libraries(mdesc_live PRIVATE ${CMAKE_DL_LIBS})
  target_compile_definitions(mdesc_live PRIVATE MDESC_HAVE_ROS
    MDESC_PLUGIN_INSTALL_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/mdesc")
  # Whatever links the live module gets a plugin to load.
  add_dependencies(mdesc_live mdesc_ros)
endif()
message(STATUS "mdesc live: ROS 1 input and arm ${_live_ros}")
if(_live_rosbag)
  target_sources(mdesc_ros PRIVATE bag_bridge.cpp)
  target_link_libraries(mdesc_ros PRIVATE mdesc_rosbag_storage)
  target_compile_definitions(mdesc_ros PRIVATE MDESC_HAVE_ROSBAG)
  target_compile_definitions(mdesc_live PRIVATE MDESC_HAVE_ROSBAG)
endif()
message(STATUS "mdesc live: rosbag recording ${_live_rosbag}")
