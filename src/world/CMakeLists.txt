mdesc_add_module(world SOURCES embedded_geometry.cpp symbols.cpp json_pointer.cpp world_json.cpp world.cpp
  DEPS mdesc::sema mdesc::syntax mdesc::descriptor mdesc::diag mdesc::source
       nlohmann_json::nlohmann_json Eigen3::Eigen fmt::fmt)
