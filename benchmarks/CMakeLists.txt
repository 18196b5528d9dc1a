find_package(benchmark REQUIRED)
# All micro-benchmarks in one executable; `make bench` runs it and records benchmarks/results/.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(bench_sources)
  add_executable(mvp_bench ${bench_sources})
  mvp_link_all(mvp_bench)
  target_link_libraries(mvp_bench PRIVATE benchmark::benchmark benchmark::benchmark_main)
endif()

# Peak memory of bag conversion (a program of its own: it forks and measures the child).
add_executable(bag_convert_memory bag_convert_memory.cpp)
mvp_link_all(bag_convert_memory)
