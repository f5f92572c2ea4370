mdesc_add_module(syntax SOURCES sexpr.cpp parser.cpp name_store.cpp DEPS mdesc::diag mdesc::source)
