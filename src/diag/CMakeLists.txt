mdesc_add_module(diag SOURCES diagnostic.cpp DEPS mdesc::source PUBLIC_DEPS fmt::fmt)
