mdesc_add_module(eval SOURCES metrics.cpp plot.cpp PUBLIC_DEPS fmt::fmt)
