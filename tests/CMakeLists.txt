include(GoogleTest)

# One test executable per module: tss_add_test(NAME) builds tests/NAME.cpp.
function(tss_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE tss_inverse::tss_inverse GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  tss_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "TSS_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
endfunction()

tss_add_test(test_rotation)
tss_add_test(test_rigid_body)
tss_add_test(test_helisim_tables)
tss_add_test(test_trim)
tss_add_test(test_linearize)
tss_add_test(test_forward_simulation)
tss_add_test(test_allocation)
tss_add_test(test_model_file)
tss_add_test(test_trajectory)
tss_add_test(test_frenet)
tss_add_test(test_tss_solver)
tss_add_test(test_maneuver_file)
tss_add_test(test_cli)
target_compile_definitions(test_cli PRIVATE TSS_INVERSE_EXE="$<TARGET_FILE:tss_inverse_app>"
                                            TSS_DATA="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(test_cli tss_inverse_app)
