add_executable(tss_inverse_app main.cpp analyze_command.cpp hq_command.cpp hq_report_page.cpp
  kinds_command.cpp mte_command.cpp run_command.cpp trim_command.cpp
  validate_command.cpp)
# Compiled in two batches (a unity build): every subcommand's file compiles CLI11, which is
# header-only, and the same model headers, for a hundred lines of its own (docs/testing.md).
set_target_properties(tss_inverse_app PROPERTIES OUTPUT_NAME tss_inverse
                      UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 4)
target_link_libraries(tss_inverse_app PRIVATE tss_inverse::tss_inverse CLI11::CLI11 nlohmann_json::nlohmann_json)
tss_set_warnings(tss_inverse_app)
install(TARGETS tss_inverse_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
