mdesc_add_module(recognize SOURCES recognizer.cpp engine.cpp explain.cpp params.cpp replay.cpp DEPS mdesc::ground mdesc::descriptor mdesc::syntax PUBLIC_DEPS mdesc::trace Eigen3::Eigen fmt::fmt)
