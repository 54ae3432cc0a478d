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
add_executable(bench_lod_flight bench_lod_flight.cpp)
target_compile_definitions(bench_lod_flight PRIVATE SVS_SHARED_DATA_DIR="${SVS_SHARED_DATA_DIR}")
target_include_directories(bench_lod_flight PRIVATE ${CMAKE_SOURCE_DIR}/display/src)
target_link_libraries(bench_lod_flight PRIVATE svs::display svs::terrain PkgConfig::GLES svs_warnings)

# Geo-spatial layers (issue 7): cost of each layer gallery entry at 1024x768.
add_executable(bench_layers bench_layers.cpp)
target_compile_definitions(bench_layers PRIVATE SVS_SHARED_DATA_DIR="${SVS_SHARED_DATA_DIR}")
target_link_libraries(bench_layers PRIVATE svs::display svs::app svs::terrain svs_warnings)

# Weather layers (issue 7): cost of each layer at 1024x768 and the wind arrows that fit 30 Hz.
add_executable(bench_weather bench_weather.cpp)
target_compile_definitions(bench_weather PRIVATE SVS_SHARED_DATA_DIR="${SVS_SHARED_DATA_DIR}")
target_link_libraries(bench_weather PRIVATE svs::display svs::app svs::sim_weather svs::symbology svs_warnings)
