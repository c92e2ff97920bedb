# A standalone project that links only the numerical core of tss-inverse (no YAML, no
# expressions, no JSON): find_package(tss_inverse COMPONENTS core).
cmake_minimum_required(VERSION 3.22)
project(tss_custom_model LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(tss_inverse 0.1 REQUIRED COMPONENTS core)
add_executable(custom_model main.cpp)
target_link_libraries(custom_model PRIVATE tss_inverse::core)
