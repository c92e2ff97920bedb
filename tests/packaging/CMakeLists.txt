# A downstream project: finds the installed package and links the exported target.
cmake_minimum_required(VERSION 3.22)
project(tss_inverse_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(tss_inverse 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE tss_inverse::tss_inverse)
