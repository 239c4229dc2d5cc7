# A simulation project using the installed meshbrep package: nothing but find_package.
cmake_minimum_required(VERSION 3.20)
project(sim LANGUAGES CXX)
find_package(meshbrep 0.1 REQUIRED CONFIG)
add_executable(sim main.cpp)
target_link_libraries(sim PRIVATE meshbrep::meshbrep)
