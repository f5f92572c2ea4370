mdesc_add_module(trace SOURCES diagnose.cpp header_world.cpp lint.cpp reader.cpp text_fields.cpp writer.cpp
  DEPS fmt::fmt
  PUBLIC_DEPS mdesc::descriptor mdesc::diag mdesc::world)
