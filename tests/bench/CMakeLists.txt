# romscope_bench: Google Benchmark. Names: BM_<What>_<solver>/<marker count>.
file(GLOB bench_sources CONFIGURE_DEPENDS *.cpp)
add_executable(romscope_bench ${bench_sources})
target_link_libraries(romscope_bench PRIVATE romscope::core benchmark::benchmark benchmark::benchmark_main)
romscope_warnings(romscope_bench)
