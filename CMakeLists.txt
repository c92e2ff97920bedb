cmake_minimum_required(VERSION 3.22)
project(tss_inverse VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Two-timescale inverse simulation of rotorcraft maneuvers")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TSS_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(TSS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TSS_BUILD_BENCHMARKS "Build the Google Benchmark suite" ON)
option(TSS_BUILD_APPS "Build the tss_inverse command" ON)
option(TSS_BUILD_FUZZERS "Build the libFuzzer harnesses (clang only; see fuzz/)" OFF)

# Reading maneuver and model files (also compiled on its own by the fuzz harness).
set(TSS_INPUT_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/input_error.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/model_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/builtin_models.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/maneuver_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/text_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/trajectory_table.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/trajectory/expression_function.cpp)

include(GNUInstallDirs)
include(cmake/Warnings.cmake)
if(TSS_BUILD_FUZZERS)
  # The fuzz preset builds the harness alone (clang), without the solvers, the tests or the
  # dependencies only they need.
  add_subdirectory(fuzz)
  return()
endif()
include(cmake/Dependencies.cmake)

# Where the shipped models live: the build tree for tests, the install tree for users.
set(TSS_DATA_INSTALL_DIR "${CMAKE_INSTALL_DATADIR}/tss_inverse")

add_library(tss_inverse
  ${TSS_INPUT_SOURCES}
  src/io/run_output.cpp
  src/inverse/instantiations.cpp
  src/sim/cvode_integrator.cpp)
add_library(tss_inverse::tss_inverse ALIAS tss_inverse)
target_include_directories(tss_inverse PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tss_inverse
  PUBLIC Eigen3::Eigen NLopt::nlopt
  PRIVATE yaml-cpp SUNDIALS::cvode SUNDIALS::nvecserial muparser::muparser nlohmann_json::nlohmann_json)
target_compile_definitions(tss_inverse PRIVATE
  TSS_SOURCE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  TSS_INSTALLED_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/tss_inverse")
tss_set_warnings(tss_inverse)
set_target_properties(tss_inverse PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME tss_inverse)

if(TSS_BUILD_APPS)
  add_subdirectory(apps/tss_inverse)
endif()
if(TSS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TSS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

include(cmake/Install.cmake)
