mdesc_add_module(diag SOURCES diagnostic.cpp suggest.cpp DEPS mdesc::source PUBLIC_DEPS fmt::fmt)
