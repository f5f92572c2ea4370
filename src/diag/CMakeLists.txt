mdesc_add_module(diag
  SOURCES diagnostic.cpp fixit.cpp render_json.cpp render_sarif.cpp render_text.cpp render_util.cpp
          suggest.cpp warning_flags.cpp
  DEPS mdesc::source nlohmann_json::nlohmann_json
  PUBLIC_DEPS fmt::fmt)
