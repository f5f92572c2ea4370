mdesc_add_module(eval SOURCES metrics.cpp)
