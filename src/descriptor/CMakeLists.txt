mdesc_add_module(descriptor SOURCES registry.cpp)
