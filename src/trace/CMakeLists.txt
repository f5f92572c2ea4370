mdesc_add_module(trace SOURCES reader.cpp writer.cpp diagnose.cpp
  DEPS fmt::fmt
  PUBLIC_DEPS mdesc::descriptor mdesc::diag)
