# libFuzzer harness over maneuver parsing and validation; clang only (scripts/fuzz, CMake
# preset `fuzz`). Compiles the input sources itself, so the solvers are not built.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TSS_BUILD_FUZZERS needs clang (use the `fuzz` preset)")
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(muparser REQUIRED)

# The readers, compiled once for every harness.
add_library(fuzz_inputs OBJECT ${TSS_INPUT_SOURCES})
target_include_directories(fuzz_inputs PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(fuzz_inputs PUBLIC Eigen3::Eigen yaml-cpp muparser::muparser)
target_compile_definitions(fuzz_inputs PUBLIC TSS_NO_EXTERN_TEMPLATES)
target_compile_options(fuzz_inputs PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                                           -fno-sanitize-recover=all)
tss_set_warnings(fuzz_inputs)

add_executable(fuzz_maneuver_file fuzz_maneuver_file.cpp)
target_link_libraries(fuzz_maneuver_file PRIVATE fuzz_inputs)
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

# One harness per other reader (fuzz_reader.cpp): model files, the MTE standard, response
# types, the Level charts.
foreach(reader MODEL STANDARD RESPONSE_TYPE LEVEL_CHARTS)
  string(TOLOWER "${reader}" name)
  add_executable(fuzz_${name} fuzz_reader.cpp)
  target_link_libraries(fuzz_${name} PRIVATE fuzz_inputs)
  target_compile_definitions(fuzz_${name} PRIVATE TSS_FUZZ_READER=TSS_FUZZ_${reader})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined
                                              -fno-sanitize-recover=all)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  tss_set_warnings(fuzz_${name})
endforeach()
