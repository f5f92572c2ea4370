mdesc_add_module(source SOURCES source.cpp)
