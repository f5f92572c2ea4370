mdesc_add_module(descriptor
  SOURCES registry.cpp geometry.cpp attribute_json.cpp cost.cpp motion_table.cpp
  PUBLIC_DEPS mdesc::diag Eigen3::Eigen nlohmann_json::nlohmann_json)
# The cost kernels never read errno: sqrt becomes one instruction, without a call for errno.
target_compile_options(mdesc_descriptor PRIVATE -fno-math-errno)
