find_package(ZLIB REQUIRED)
# The svs program: subcommands, the whole-program configuration, the frame
# loop shared by run / replay / bench / soak, the gallery, interactive controls and
# the datalink, terrain and weather tools. A library so the replay-driven
# end-to-end tests and the config tests call it directly; main.cpp only parses
# the command line.
add_library(svs_app STATIC
  src/config.cpp
  src/interactive.cpp
  src/gallery.cpp
  src/gallery_layers.cpp
  src/gallery_weather.cpp
  src/scene.cpp
  src/terrain_pose.cpp
  src/session.cpp
  src/frame_inputs.cpp
  src/frame_loop.cpp
  src/stop_signal.cpp
  src/layers.cpp
  src/scenario_display.cpp
  src/report_images.cpp
  src/commands.cpp
  src/replay.cpp
  src/replay_check.cpp
  src/recording.cpp
  src/nexrad_weather.cpp
  src/uat_replay.cpp
  src/bench.cpp
  src/soak.cpp
  src/scenario_commands.cpp
  src/datalink_options.cpp
  src/live_datalink.cpp
  src/prep.cpp
  src/monitor.cpp
  src/record.cpp
  src/weather_command.cpp)
add_library(svs::app ALIAS svs_app)
target_include_directories(svs_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# bench finds the scenario files of an installed program in the source tree.
set_source_files_properties(src/bench.cpp PROPERTIES COMPILE_DEFINITIONS SVS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# A recording names the program that made it.
set_source_files_properties(src/record.cpp PROPERTIES COMPILE_DEFINITIONS SVS_VERSION="${PROJECT_VERSION}")
target_link_libraries(svs_app
  PUBLIC svs::core svs::display svs::datalink svs::sim svs::sim_weather svs::terrain svs::symbology CLI11::CLI11
  PRIVATE svs_warnings tomlplusplus::tomlplusplus spdlog::spdlog ZLIB::ZLIB)

add_executable(svs src/main.cpp)
target_link_libraries(svs PRIVATE svs_app svs_warnings CLI11::CLI11 spdlog::spdlog)
