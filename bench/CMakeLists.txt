find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS *.cpp)
add_executable(neuroloop_bench ${bench_sources})
target_link_libraries(neuroloop_bench PRIVATE neuroloop_engine benchmark::benchmark)
