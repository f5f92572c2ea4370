mdesc_add_module(syntax SOURCES sexpr.cpp parser.cpp ast_arena.cpp DEPS mdesc::diag mdesc::source)
