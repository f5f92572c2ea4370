# A program built against an installed mdesc, as a user of the libraries would write it.
cmake_minimum_required(VERSION 3.25)
project(mdesc_consumer LANGUAGES CXX)
find_package(mdesc 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_compile_features(consumer PRIVATE cxx_std_20)
target_link_libraries(consumer PRIVATE mdesc::mdesc)
