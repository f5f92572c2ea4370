mdesc_add_module(syntax SOURCES sexpr.cpp parser.cpp DEPS mdesc::diag mdesc::source)
