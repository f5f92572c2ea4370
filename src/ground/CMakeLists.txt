mdesc_add_module(ground SOURCES large_allocator.cpp tables.cpp join.cpp eval.cpp compile.cpp grounder.cpp reachable.cpp
  limits.cpp applicability.cpp print.cpp
  DEPS mdesc::world mdesc::sema mdesc::descriptor mdesc::diag fmt::fmt nlohmann_json::nlohmann_json)
