cmake_minimum_required(VERSION 3.22)
project(tss_inverse VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Two-timescale inverse simulation of rotorcraft maneuvers")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TSS_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(TSS_BUILD_TESTS "Build the GoogleTest suite" ON)
# The heap-allocation checks compile every solver again (without the extern templates); the
# sanitizer preset leaves them out: what they prove is a property of the release build, and
# tss_tests runs the same solvers under the sanitizers.
option(TSS_BUILD_ALLOCATION_TESTS "Build the heap-allocation checks (tests/test_allocation.cpp)" ON)
option(TSS_BUILD_BENCHMARKS "Build the Google Benchmark suite" ON)
option(TSS_BUILD_APPS "Build the tss_inverse command" ON)
option(TSS_BUILD_FUZZERS "Build the libFuzzer harnesses (clang only; see fuzz/)" OFF)
option(TSS_BUILD_PYTHON "Build the Python package's module (needs Python with nanobind)" OFF)
option(TSS_WITH_JSBSIM "Build the JSBSim model adapter (scripts/setup-jsbsim first)" OFF)
# The function model compiled for state sizes 12 and 16 alone instead of 12 to 16: the
# sanitizer preset's, whose subject is the code, not the sizes (tss/models/function/compiled.hpp).
option(TSS_FUNCTION_MODEL_ENDS_ONLY "Compile the function model for state sizes 12 and 16 only" OFF)

# Each shipped model is a folder: include/tss/models/NAME (the model, its compiled.hpp and its
# I/O plug-in plugin.hpp, registered in include/tss/models/builtin_models.hpp) and
# src/models/NAME (its explicit instantiations, into tss_inverse::models, and the plug-in's
# plugin*.cpp, into tss_inverse::io). The folders are globbed so that a new model needs no
# edit here.
file(GLOB TSS_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/models/*/*.cpp)
file(GLOB TSS_MODEL_PLUGIN_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/src/models/*/plugin*.cpp)
list(REMOVE_ITEM TSS_MODEL_SOURCES ${TSS_MODEL_PLUGIN_SOURCES})
if(TSS_FUNCTION_MODEL_ENDS_ONLY)
  list(FILTER TSS_MODEL_SOURCES EXCLUDE REGEX "/function/instantiations_1[345]\\.cpp$")
endif()

# Reading maneuver and model files (also compiled on its own by the fuzz harness).
set(TSS_INPUT_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/input_error.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/model_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/helisim_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/model_registry.cpp
  ${TSS_MODEL_PLUGIN_SOURCES}
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/flight_test_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/builtin_models.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/maneuver_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/mte_standard_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/solver_section.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/environment_section.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/yaml_overrides.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/text_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/trajectory_table.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/response_type_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/hq_levels_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/trajectory/expression_function.cpp)

include(GNUInstallDirs)
include(cmake/Ccache.cmake)
include(cmake/Warnings.cmake)
# Where the shipped models live in an installed tree (the build tree links the same path
# beside its executables to the source's data/, see below).
set(TSS_DATA_INSTALL_DIR "${CMAKE_INSTALL_DATADIR}/tss_inverse")
# The absolute path compiled into tss_inverse::io as the last place to look for the data: set
# once, from the prefix of the first configure. A cache variable, so that a later prefix
# (scikit-build-core installs the Python package from build/release into a temporary wheel
# prefix) neither recompiles the I/O layer nor points it at a directory that goes away.
set(TSS_INSTALLED_DATA_DIR "${CMAKE_INSTALL_FULL_DATADIR}/tss_inverse" CACHE PATH
    "Where the installed library looks for its data (models, maneuvers)")
if(TSS_BUILD_FUZZERS)
  # The fuzz preset builds the harness alone (clang), without the solvers, the tests or the
  # dependencies only they need.
  add_subdirectory(fuzz)
  return()
endif()
include(cmake/Dependencies.cmake)

# tss_inverse::core: the header-only numerical core (any model) and its compiled parts: the
# NLopt and CVODE glue. It names no model. Eigen is its only public dependency; NLopt and
# SUNDIALS stay private.
add_library(tss_inverse_core
  src/numerics/slsqp.cpp
  src/numerics/box_least_squares.cpp
  src/numerics/eigenvalues.cpp
  src/analysis/transmission_zeros.cpp
  src/hq/small_amplitude.cpp
  src/hq/spectral_estimate.cpp
  src/hq/frequency_response.cpp
  src/hq/stabilizer.cpp
  src/hq/pilot_stick.cpp
  src/sim/cvode_integrator.cpp
  src/sim/tracking_feedback.cpp)
add_library(tss_inverse::core ALIAS tss_inverse_core)
target_include_directories(tss_inverse_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tss_inverse_core
  PUBLIC Eigen3::Eigen
  PRIVATE NLopt::nlopt SUNDIALS::cvode SUNDIALS::nvecserial)
tss_set_warnings(tss_inverse_core)
set_target_properties(tss_inverse_core PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME core)

# tss_inverse::models: the shipped models with their solvers and analysis compiled once
# (extern templates in include/tss/models/*/compiled.hpp).
add_library(tss_inverse_models ${TSS_MODEL_SOURCES})
add_library(tss_inverse::models ALIAS tss_inverse_models)
target_link_libraries(tss_inverse_models PUBLIC tss_inverse_core)
tss_set_warnings(tss_inverse_models)
if(TSS_FUNCTION_MODEL_ENDS_ONLY)
  target_compile_definitions(tss_inverse_models PUBLIC TSS_FUNCTION_MODEL_ENDS_ONLY)
endif()
set_target_properties(tss_inverse_models PROPERTIES POSITION_INDEPENDENT_CODE ON
                      EXPORT_NAME models)

# tss_inverse::io: maneuver and model files, expressions, tables, CSV and JSON output.
add_library(tss_inverse_io ${TSS_INPUT_SOURCES} src/io/run_output.cpp src/io/mte_report.cpp src/io/agility.cpp src/io/solve_maneuver.cpp
  src/io/trim_report.cpp src/io/hq_report.cpp
  src/io/hq_sweep.cpp src/io/pilot_stick_report.cpp)
add_library(tss_inverse::io ALIAS tss_inverse_io)
target_link_libraries(tss_inverse_io
  PUBLIC tss_inverse_models
  PRIVATE yaml-cpp muparser::muparser nlohmann_json::nlohmann_json)
# On the one file that uses it: an absolute path in the flags of every I/O file would make a
# second clone (another path) recompile all of them (cmake/Ccache.cmake).
set_source_files_properties(src/io/builtin_models.cpp PROPERTIES COMPILE_DEFINITIONS
  "TSS_INSTALLED_DATA_DIR=\"${TSS_INSTALLED_DATA_DIR}\"")
tss_set_warnings(tss_inverse_io)
# Compiled in batches of six files (a unity build): each of these files parses the same heavy
# headers (Eigen, yaml-cpp, the models) for a few lines of its own, so one translation unit per
# batch costs about a quarter of the compile time of one per file, and a one-file change still
# recompiles only its batch (docs/testing.md).
set_target_properties(tss_inverse_io PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME io
                      UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
# The registry's file is compiled alone whether or not the JSBSim adapter gives it definitions
# (cmake/Jsbsim.cmake), so that switching the adapter on does not reshuffle the batches.
set_source_files_properties(src/io/model_registry.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# The sweep instantiates a forward simulation of every model: compiled alone, so that it does
# not lengthen one batch (or recompile one when it changes).
set_source_files_properties(src/io/hq_sweep.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

if(TSS_WITH_JSBSIM)
  include(cmake/Jsbsim.cmake)
endif()

# tss_inverse::tss_inverse: all three.
add_library(tss_inverse INTERFACE)
add_library(tss_inverse::tss_inverse ALIAS tss_inverse)
target_link_libraries(tss_inverse INTERFACE tss_inverse_core tss_inverse_models tss_inverse_io)
set_target_properties(tss_inverse PROPERTIES EXPORT_NAME tss_inverse)

# The build tree mirrors an installed one for its executables (apps/X/exe, bench/exe): the
# shipped data are found at ../share/tss_inverse from the executable's directory.
foreach(dir share apps/share)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/${dir})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_BINARY_DIR}/${dir}/tss_inverse SYMBOLIC)
endforeach()

if(TSS_BUILD_APPS OR TSS_BUILD_PYTHON)  # the Python package carries the command
  add_subdirectory(apps/tss_inverse)
endif()
if(TSS_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(TSS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TSS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

include(cmake/Install.cmake)
