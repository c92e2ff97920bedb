add_executable(tss_bench bench_model.cpp)
target_link_libraries(tss_bench PRIVATE tss_inverse::tss_inverse benchmark::benchmark)
tss_set_warnings(tss_bench)
