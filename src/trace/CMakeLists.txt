mdesc_add_module(trace SOURCES reader.cpp text_fields.cpp writer.cpp
  DEPS mdesc::diag fmt::fmt
  PUBLIC_DEPS mdesc::descriptor)
