mdesc_add_module(recognize SOURCES recognizer.cpp engine.cpp explain.cpp DEPS mdesc::ground mdesc::descriptor mdesc::syntax PUBLIC_DEPS Eigen3::Eigen fmt::fmt)
