find_package(benchmark REQUIRED)

add_executable(bench_reference bench_reference.cpp)
target_link_libraries(bench_reference PRIVATE dualeye_host benchmark::benchmark)
