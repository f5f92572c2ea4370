mdesc_add_module(sema
  SOURCES name_index.cpp domain_model.cpp check.cpp formula.cpp motion.cpp hygiene.cpp problem.cpp requirements.cpp
          parallel_check.cpp
          suggest.cpp
  DEPS mdesc::descriptor mdesc::diag mdesc::source mdesc::syntax)
