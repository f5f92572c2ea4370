mdesc_add_module(recognize SOURCES recognizer.cpp PUBLIC_DEPS Eigen3::Eigen)
