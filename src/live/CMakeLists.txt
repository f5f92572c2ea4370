# Live mode: the fixed-rate loop, its inputs and arms (live.md). The spacenav and ROS backends
# are built when their packages are found (scripts/deps.sh live installs them).
option(MDESC_WITH_SPACENAV "Build the spacenav input (libspnav) when found" ON)
option(MDESC_WITH_ROS "Build the ROS 1 input and arm (kinova-ros) when found" ON)

set(_live_sources
  command_line.cpp factory.cpp line_reader.cpp loop.cpp record.cpp shaping.cpp signal.cpp
  sim_arm.cpp stats.cpp stream_inputs.cpp)

find_path(MDESC_SPNAV_INCLUDE_DIR spnav.h)
find_library(MDESC_SPNAV_LIBRARY spnav)
find_path(MDESC_X11_INCLUDE_DIR X11/Xlib.h)
set(_live_spacenav OFF)
if(MDESC_WITH_SPACENAV AND MDESC_SPNAV_INCLUDE_DIR AND MDESC_SPNAV_LIBRARY AND MDESC_X11_INCLUDE_DIR)
  set(_live_spacenav ON)
  list(APPEND _live_sources spacenav_input.cpp)
endif()

mdesc_add_module(live SOURCES ${_live_sources}
  PUBLIC_DEPS Eigen3::Eigen
  DEPS fmt::fmt nlohmann_json::nlohmann_json)

if(_live_spacenav)
  # spnav.h includes Xlib.h (libspnav is built with X11 support); -lm per live.md.
  target_include_directories(mdesc_live PRIVATE ${MDESC_SPNAV_INCLUDE_DIR} ${MDESC_X11_INCLUDE_DIR})
  target_link_libraries(mdesc_live PRIVATE ${MDESC_SPNAV_LIBRARY} m)
  target_compile_definitions(mdesc_live PRIVATE MDESC_HAVE_SPACENAV)
endif()
message(STATUS "mdesc live: spacenav input ${_live_spacenav}")
