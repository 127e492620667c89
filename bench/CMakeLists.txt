find_package(benchmark REQUIRED)

# bench_fitness: fitness per backend and population. bench_pipeline: segmentation and whole tracker frames.
foreach(program IN ITEMS bench_fitness bench_pipeline bench_evolution)
  add_executable(${program} ${program}.cpp)
  target_link_libraries(${program} PRIVATE dualeye_host benchmark::benchmark)
endforeach()
