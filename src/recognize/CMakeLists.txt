mdesc_add_module(recognize
  SOURCES recognizer.cpp engine.cpp explain.cpp explain_render.cpp lint.cpp load.cpp moment.cpp
          params.cpp replay.cpp replay_render.cpp starter.cpp load_report.cpp
  DEPS mdesc::shell mdesc::sema mdesc::ground mdesc::descriptor mdesc::syntax nlohmann_json::nlohmann_json
  PUBLIC_DEPS mdesc::world mdesc::trace Eigen3::Eigen fmt::fmt)
