include(GoogleTest)

# One test file per module, linked into one executable (one link step per build, which
# keeps CI's two full builds short).
set(TSS_TEST_SOURCES
  test_rotation.cpp
  test_rigid_body.cpp
  test_helisim_tables.cpp
  test_trim.cpp
  test_linearize.cpp
  test_forward_simulation.cpp
  test_model_file.cpp
  test_trajectory.cpp
  test_frenet.cpp
  test_tss_solver.cpp
  test_maneuver_file.cpp
  test_maneuver_overrides.cpp
  test_options_checked_once.cpp
  test_analysis.cpp
  test_lo_solver.cpp
  test_cli.cpp
  test_cli_input_errors.cpp
  test_model_types_linear.cpp
  test_model_types_nonlinear.cpp
  test_properties.cpp
  test_solve.cpp
  test_helisim_model.cpp
  test_helisim_validation.cpp
  test_helisim_inverse.cpp
  test_cli_nonlinear.cpp
  test_box_least_squares.cpp
  test_finite_difference.cpp
  test_held_limit.cpp
  test_mte_courses.cpp
  test_hq_metrics.cpp
  test_mte_standard.cpp
  test_mte_flights.cpp
  test_method_agreement.cpp
  test_environment.cpp
  test_environment_flights.cpp
  test_power.cpp
  test_function_model.cpp
  test_cli_mte.cpp
  test_saturation.cpp
  test_cli_saturation.cpp
  test_hq_criteria.cpp
  test_tracking_feedback.cpp
  test_input_file_rules.cpp
  test_pilot_stick.cpp)

add_executable(tss_tests ${TSS_TEST_SOURCES})
target_link_libraries(tss_tests PRIVATE tss_inverse::tss_inverse GTest::gtest_main
                                        nlohmann_json::nlohmann_json)
# The example's model (examples/custom_model) is one of the model types the suite flies.
target_include_directories(tss_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                             ${PROJECT_SOURCE_DIR}/examples/custom_model)
tss_set_warnings(tss_tests)
# The headers most test files parse, once for all of them (about 9 s of parsing per file).
target_precompile_headers(tss_tests PRIVATE <gtest/gtest.h> <Eigen/Dense> <nlohmann/json.hpp>
  <tss/models/compiled_models.hpp> <tss/io/maneuver_file.hpp> <tss/io/solve_maneuver.hpp>
  "model_fixtures.hpp")
# With the precompiled header GCC 12 reports false -Warray-bounds positives in these files'
# std::string concatenations; they are cheap to compile on their own.
set_source_files_properties(test_cli.cpp test_cli_input_errors.cpp test_properties.cpp
  test_cli_nonlinear.cpp test_cli_saturation.cpp test_options_checked_once.cpp test_cli_mte.cpp
  test_maneuver_file.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
# Where the data and the command are: compiled into test_paths.cpp alone (a second clone, at
# another path, then recompiles that file only; see test_paths.hpp).
target_sources(tss_tests PRIVATE test_paths.cpp lagged_bo105.cpp)
# It compiles the lagged model's solvers, which the precompiled header declares extern.
set_source_files_properties(lagged_bo105.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
set_source_files_properties(test_paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "TSS_INVERSE_EXE=\"$<TARGET_FILE:tss_inverse_app>\";TSS_DATA=\"${PROJECT_SOURCE_DIR}/data\"")
add_dependencies(tss_tests tss_inverse_app)
gtest_discover_tests(tss_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "TSS_DATA_DIR=${PROJECT_SOURCE_DIR}/data")

# The allocation checks replace the global operator new and switch on Eigen's run-time
# malloc check, so they get an executable of their own that compiles the solvers itself.
if(TSS_BUILD_ALLOCATION_TESTS)
  add_executable(tss_allocation_tests test_allocation.cpp)
  target_link_libraries(tss_allocation_tests PRIVATE tss_inverse::tss_inverse GTest::gtest_main)
  target_include_directories(tss_allocation_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                          ${PROJECT_SOURCE_DIR}/examples/custom_model)
  target_compile_definitions(tss_allocation_tests PRIVATE EIGEN_RUNTIME_NO_MALLOC
                                                          TSS_NO_EXTERN_TEMPLATES)
  tss_set_warnings(tss_allocation_tests)
  gtest_discover_tests(tss_allocation_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "TSS_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
endif()

# The JSBSim adapter's tests (TSS_WITH_JSBSIM; ctest --preset jsbsim runs only these, by label).
if(TSS_WITH_JSBSIM)
  add_executable(tss_jsbsim_tests jsbsim/test_jsbsim.cpp)
  target_link_libraries(tss_jsbsim_tests PRIVATE tss_inverse::tss_inverse GTest::gtest_main)
  target_include_directories(tss_jsbsim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(tss_jsbsim_tests PRIVATE
    "TSS_INVERSE_EXE=\"$<TARGET_FILE:tss_inverse_app>\""
    "TSS_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\""
    "TSS_JSBSIM_DEFAULT_ROOT=\"${TSS_JSBSIM_DIR}/source\"")
  add_dependencies(tss_jsbsim_tests tss_inverse_app)
  tss_set_warnings(tss_jsbsim_tests)
  # The numbers of docs/jsbsim.md: the trim comparison table, a maneuver flown and replayed,
  # the cost of TSS and LO.
  foreach(tool trim_table fly_and_replay cost_table)
    add_executable(tss_jsbsim_${tool} jsbsim/${tool}.cpp)
    target_link_libraries(tss_jsbsim_${tool} PRIVATE tss_inverse::tss_inverse)
    target_compile_definitions(tss_jsbsim_${tool} PRIVATE
      "TSS_JSBSIM_DEFAULT_ROOT=\"${TSS_JSBSIM_DIR}/source\"")
    tss_set_warnings(tss_jsbsim_${tool})
  endforeach()
  gtest_discover_tests(tss_jsbsim_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS jsbsim
                                  ENVIRONMENT "TSS_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
endif()
