# bench_model.cpp: unit costs (derivative, forward simulation); bench_inverse.cpp: the methods.
add_executable(tss_bench bench_model.cpp bench_inverse.cpp)
target_link_libraries(tss_bench PRIVATE tss_inverse::tss_inverse benchmark::benchmark)
tss_set_warnings(tss_bench)
