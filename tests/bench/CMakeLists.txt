# Benchmarks are programs that print figures; they are built, not run, by ctest.
find_package(benchmark REQUIRED)
add_executable(bench_terrain_draw bench_terrain_draw.cpp)
target_compile_definitions(bench_terrain_draw PRIVATE SVS_SHARED_DATA_DIR="${SVS_SHARED_DATA_DIR}")
target_link_libraries(bench_terrain_draw PRIVATE svs::display svs::terrain svs::symbology benchmark::benchmark svs_warnings)
add_executable(bench_passes bench_passes.cpp)
target_compile_definitions(bench_passes PRIVATE SVS_SHARED_DATA_DIR="${SVS_SHARED_DATA_DIR}")
target_link_libraries(bench_passes PRIVATE svs::display svs::terrain svs::symbology svs_warnings)

# Terrain LOD (issue 3): table-printing programs, not timed tests.
add_executable(bench_tin_simplify bench_tin_simplify.cpp)
target_compile_definitions(bench_tin_simplify PRIVATE SVS_SHARED_DATA_DIR="${SVS_SHARED_DATA_DIR}")
target_link_libraries(bench_tin_simplify PRIVATE svs::terrain svs_warnings)
add_executable(bench_prep bench_prep.cpp)
target_compile_definitions(bench_prep PRIVATE SVS_SHARED_DATA_DIR="${SVS_SHARED_DATA_DIR}")
target_link_libraries(bench_prep PRIVATE svs::terrain svs_warnings)
