mdesc_add_module(eval SOURCES fit.cpp metrics.cpp plot.cpp simulate.cpp DEPS mdesc::recognize mdesc::trace mdesc::world mdesc::ground mdesc::descriptor PUBLIC_DEPS fmt::fmt Eigen3::Eigen)
