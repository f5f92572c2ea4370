mdesc_add_module(trace SOURCES reader.cpp writer.cpp
  DEPS mdesc::diag fmt::fmt
  PUBLIC_DEPS mdesc::descriptor)
