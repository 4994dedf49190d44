find_package(benchmark REQUIRED)
add_executable(afcis_bench kernel_bench.cc)
target_link_libraries(afcis_bench PRIVATE afcis_objectives Ceres::ceres benchmark::benchmark)
