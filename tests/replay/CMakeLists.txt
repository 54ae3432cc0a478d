# Replay-driven end-to-end tests: the simulator flies a scenario, its messages
# go over loopback UDP into the display's real datalink, frames are rendered on
# the virtual clock and checked (golden images, failure annunciation, stats).
svs_add_test(test_replay SOURCES test_replay.cpp
  LIBS svs::app svs_openimageio LABELS "replay;gl")
target_include_directories(test_replay PRIVATE ${CMAKE_SOURCE_DIR}/tests/display)
target_compile_definitions(test_replay PRIVATE SVS_REPLAY_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  SVS_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/sim/scenarios")

# The built-in default scenario, whole approach, through the svs program.
add_test(NAME Svs.ReplayDefaultScenarioEndToEnd
  COMMAND ${CMAKE_COMMAND} -DSVS=$<TARGET_FILE:svs> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/replay-default
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_replay_default.cmake)
set_tests_properties(Svs.ReplayDefaultScenarioEndToEnd PROPERTIES LABELS "cli;replay" TIMEOUT 900)
add_test(NAME Svs.ReplayRejectsAScenarioWithATypo
  COMMAND svs replay ${CMAKE_CURRENT_SOURCE_DIR}/data/typo.toml --out ${CMAKE_CURRENT_BINARY_DIR}/replay-typo)
set_tests_properties(Svs.ReplayRejectsAScenarioWithATypo PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "typo.toml:6: unknown key approach.glidslope_deg")
add_test(NAME Svs.ReplayOfACanScenarioNeedsAnInterface
  COMMAND svs replay ${CMAKE_SOURCE_DIR}/sim/scenarios/kauai-princeville-can.toml --out ${CMAKE_CURRENT_BINARY_DIR}/replay-nocan)
set_tests_properties(Svs.ReplayOfACanScenarioNeedsAnInterface PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "over CAN: give --can IFACE")

# svs bench: a short real-time run, checked for its outputs, not its timings
# (those are the benchmark's own figures, docs/bench.md).
add_test(NAME Svs.BenchDefaultScenarioWritesItsReport
  COMMAND ${CMAKE_COMMAND} -DSVS=$<TARGET_FILE:svs> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bench-default
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_default.cmake)
set_tests_properties(Svs.BenchDefaultScenarioWritesItsReport PROPERTIES LABELS "cli;bench" TIMEOUT 300)
add_test(NAME Svs.BenchRejectsAnUnknownProfile
  COMMAND svs bench default --profile fast --duration 1 --out ${CMAKE_CURRENT_BINARY_DIR}/bench-bad)
set_tests_properties(Svs.BenchRejectsAnUnknownProfile PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "unknown render profile .fast.")
add_test(NAME Svs.BenchOfACanScenarioSaysItIsUdpOnly
  COMMAND svs bench ${CMAKE_SOURCE_DIR}/sim/scenarios/kauai-princeville-can.toml --duration 1
          --out ${CMAKE_CURRENT_BINARY_DIR}/bench-can)
set_tests_properties(Svs.BenchOfACanScenarioSaysItIsUdpOnly PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "over CAN: svs bench sends over loopback UDP only")

svs_script_tests_use_cache()

# Replay-driven CI from a real recording (issue 20): svs sim live over loopback
# UDP into svs record, two byte-identical replays of the recording, goldens from
# the first (pass), a 2-degree heading alignment against them (fail, with the
# diff report), and the render times against a baseline.
add_test(NAME Svs.RecordingReplaysIdenticallyAndFailsOnAHeadingOffset
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_replay_recording.sh $<TARGET_FILE:svs> ${CMAKE_CURRENT_BINARY_DIR}/recording)
set_tests_properties(Svs.RecordingReplaysIdenticallyAndFailsOnAHeadingOffset PROPERTIES LABELS "cli;replay;gl" TIMEOUT 300)

# A real FlightGear flight (scripts/record-flightgear.sh: FlightGear 2020.3's
# c172p from Lihue towards Kauai's mountains, native FDM and the generic svs
# protocol at 30 Hz) replayed against its committed goldens, as a CI job would
# (docs/replay-ci.md). The manifest names the Kauai DEM: 77 without ../shared.
add_test(NAME Svs.FlightGearRecordingMatchesItsGoldens
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_recording_goldens.sh $<TARGET_FILE:svs>
          ${CMAKE_CURRENT_SOURCE_DIR}/recordings/flightgear-phli ${CMAKE_CURRENT_BINARY_DIR}/flightgear-phli
          ${SVS_SHARED_DATA_DIR}/dem/N22W160.hgt)
set_tests_properties(Svs.FlightGearRecordingMatchesItsGoldens PROPERTIES LABELS "cli;replay;gl" TIMEOUT 300 SKIP_RETURN_CODE 77)
