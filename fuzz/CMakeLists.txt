# libFuzzer harness over maneuver parsing and validation; clang only (scripts/fuzz, CMake
# preset `fuzz`). Compiles the input sources itself, so the solvers are not built.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TSS_BUILD_FUZZERS needs clang (use the `fuzz` preset)")
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(muparser REQUIRED)

add_executable(fuzz_maneuver_file fuzz_maneuver_file.cpp ${TSS_INPUT_SOURCES})
target_include_directories(fuzz_maneuver_file PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(fuzz_maneuver_file PRIVATE Eigen3::Eigen yaml-cpp muparser::muparser)
target_compile_definitions(fuzz_maneuver_file PRIVATE TSS_NO_EXTERN_TEMPLATES)
# The absolute paths on the files that use them only (a clone elsewhere recompiles those two;
# cmake/Ccache.cmake).
set_property(SOURCE fuzz_maneuver_file.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  "TSS_FUZZ_DATA_DIR=\"${PROJECT_SOURCE_DIR}/data\""
  "TSS_FUZZ_INPUTS_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/inputs\"")
set_property(SOURCE ${PROJECT_SOURCE_DIR}/src/io/builtin_models.cpp APPEND PROPERTY
  COMPILE_DEFINITIONS "TSS_INSTALLED_DATA_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/tss_inverse\"")
target_compile_options(fuzz_maneuver_file PRIVATE -fsanitize=fuzzer,address,undefined
                                                  -fno-sanitize-recover=all)
target_link_options(fuzz_maneuver_file PRIVATE -fsanitize=fuzzer,address,undefined)
tss_set_warnings(fuzz_maneuver_file)
