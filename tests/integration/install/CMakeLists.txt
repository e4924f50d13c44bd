cmake_minimum_required(VERSION 3.25)
project(consumer CXX)
# The documented use of the installed package (docs/deploy.md): the solver alone, and the transport with it.
find_package(Poinsot 0.1 REQUIRED COMPONENTS solver transport)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE poinsot::solver poinsot::transport)
