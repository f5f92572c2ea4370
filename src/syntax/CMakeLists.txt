mdesc_add_module(syntax SOURCES sexpr.cpp parser.cpp ast_arena.cpp format.cpp format_files.cpp DEPS mdesc::diag mdesc::source)
