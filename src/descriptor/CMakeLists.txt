mdesc_add_module(descriptor
  SOURCES registry.cpp geometry.cpp attribute_json.cpp cost.cpp motion_table.cpp
  PUBLIC_DEPS Eigen3::Eigen nlohmann_json::nlohmann_json)
