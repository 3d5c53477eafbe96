# A tiny downstream project: proves that an installed ilamesh is usable with find_package.
cmake_minimum_required(VERSION 3.25)
project(ilamesh_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(ilamesh REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ila::ila)
