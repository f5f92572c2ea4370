mdesc_add_module(source SOURCES source.cpp utf8.cpp)
