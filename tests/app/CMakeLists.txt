# The program's own logic: the configuration file and the interactive controls (no GL).
svs_add_test(test_app SOURCES test_config.cpp test_interactive.cpp test_soak.cpp test_nexrad_weather.cpp test_uat_replay.cpp test_evdev_keys.cpp
  LIBS svs::app svs::display LABELS app)

# The frame step through real GL (headless EGL) on a real DEM.
svs_add_test(test_frame_loop SOURCES test_frame_loop.cpp
  LIBS svs::app svs::display LABELS "app;gl")

# SIGTERM / SIGINT end svs run and svs replay cleanly: the summary and the
# timing file for what ran, exit 128 + the signal.
set(svs_signal_dir ${CMAKE_CURRENT_BINARY_DIR}/signal)
file(MAKE_DIRECTORY ${svs_signal_dir})
add_test(NAME Svs.RunStoppedBySigtermWritesItsTiming
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_stop_signal.sh $<TARGET_FILE:svs> ${svs_signal_dir}/run TERM
          run --frames 100000 --capture-every 100000)
add_test(NAME Svs.ReplayStoppedBySigintWritesItsStats
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_stop_signal.sh $<TARGET_FILE:svs> ${svs_signal_dir}/replay INT
          replay default --size 160x120)
set_tests_properties(Svs.RunStoppedBySigtermWritesItsTiming Svs.ReplayStoppedBySigintWritesItsStats
  PROPERTIES LABELS cli TIMEOUT 120)

# svs run --uat: the shared dump978 capture replayed as a live, paced FIS-B source
# (skipped, 77, without ../shared unless on CI).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME Svs.RunReplaysAUatCaptureAsALiveSource
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_uat_replay.py $<TARGET_FILE:svs>
            ${SVS_SHARED_DATA_DIR}/weather/fisb/dump978_sample-data.txt.gz)
  set_tests_properties(Svs.RunReplaysAUatCaptureAsALiveSource PROPERTIES LABELS "cli;app" SKIP_RETURN_CODE 77
    PASS_REGULAR_EXPRESSION "check_uat_replay: ok" TIMEOUT 300)
endif()

# Exclusive datalink ports (a real second process), and a full disk (RLIMIT_FSIZE)
# under svs record and svs run.
add_test(NAME Svs.PortsAreExclusiveAndWritesFailLoudly
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_outputs_fail_loudly.sh $<TARGET_FILE:svs> ${CMAKE_CURRENT_BINARY_DIR}/outputs)
set_tests_properties(Svs.PortsAreExclusiveAndWritesFailLoudly PROPERTIES LABELS cli TIMEOUT 120)

# The svs program on real terrain: a DEM alone chooses a pose on it; a corrupt
# pyramid fails render and gallery with a count (issue 15).
svs_add_test(test_terrain_commands SOURCES test_terrain_commands.cpp
  LIBS svs::app svs::display svs::terrain LABELS "app;cli;gl")
target_compile_definitions(test_terrain_commands PRIVATE SVS_PROGRAM="$<TARGET_FILE:svs>")
target_include_directories(test_terrain_commands PRIVATE ${CMAKE_SOURCE_DIR}/tests/terrain)
add_dependencies(test_terrain_commands svs)

# SIGTERM ends svs prep cleanly: the summary of how far it got, no pyramid and
# no temporary file left, exit 143 (77: no shared data here).
add_test(NAME Svs.PrepStoppedBySigtermLeavesNothingBehind
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_stop_signal.sh $<TARGET_FILE:svs> ${svs_signal_dir}/prep TERM
          prep ${SVS_SHARED_DATA_DIR}/dem/N22W160.hgt)
set_tests_properties(Svs.PrepStoppedBySigtermLeavesNothingBehind PROPERTIES LABELS cli TIMEOUT 180 SKIP_RETURN_CODE 77)

# Input sanity (issue 17): the documented size caps refuse their input in one
# line; a pyramid with bad tiles is rebuilt, not "up to date"; tile errors go
# to stderr.
add_test(NAME Svs.SizeCapsRefuseTheirInputInOneLine
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_input_limits.sh $<TARGET_FILE:svs> ${CMAKE_CURRENT_BINARY_DIR}/limits
          ${CMAKE_SOURCE_DIR}/sim/scenarios/default.toml)
add_test(NAME Svs.PrepRebuildsBadTilesAndTileErrorsGoToStderr
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_tiles.sh $<TARGET_FILE:svs> ${CMAKE_CURRENT_BINARY_DIR}/bad-tiles
          ${SVS_SHARED_DATA_DIR}/dem/N22W160.hgt)
set_tests_properties(Svs.SizeCapsRefuseTheirInputInOneLine Svs.PrepRebuildsBadTilesAndTileErrorsGoToStderr
  PROPERTIES LABELS cli TIMEOUT 300 SKIP_RETURN_CODE 77)

# svs soak, a short run: real RSS, descriptors and frame times, and each
# injected fault kind (pause, garbage, jump, NaN, off the DEM) in the counters.
add_test(NAME Svs.SoakReportsRealFiguresAndEveryInjectedFault
  COMMAND ${CMAKE_COMMAND} -DSVS=$<TARGET_FILE:svs> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/soak
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_soak.cmake)
set_tests_properties(Svs.SoakReportsRealFiguresAndEveryInjectedFault PROPERTIES LABELS "cli;gl" TIMEOUT 300)

svs_script_tests_use_cache()
