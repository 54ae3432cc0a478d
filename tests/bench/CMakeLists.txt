# Benchmarks are programs that print figures; they are built, not run, by ctest.
find_package(benchmark REQUIRED)
add_executable(bench_terrain_draw bench_terrain_draw.cpp)
target_compile_definitions(bench_terrain_draw PRIVATE SVS_SHARED_DATA_DIR="${SVS_SHARED_DATA_DIR}")
target_link_libraries(bench_terrain_draw PRIVATE svs::display svs::terrain svs::symbology benchmark::benchmark svs_warnings)
add_executable(bench_passes bench_passes.cpp)
target_compile_definitions(bench_passes PRIVATE SVS_SHARED_DATA_DIR="${SVS_SHARED_DATA_DIR}")
target_link_libraries(bench_passes PRIVATE svs::display svs::terrain svs::symbology svs_warnings)
