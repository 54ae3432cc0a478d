find_package(ZLIB REQUIRED)
svs_add_test(test_datalink
  SOURCES test_state_store.cpp test_gdl90.cpp test_can_codecs.cpp test_sim_codecs.cpp test_weather.cpp
          test_fisb.cpp test_candump.cpp test_ingest.cpp test_udp.cpp
  LIBS svs::datalink ZLIB::ZLIB
  LABELS datalink)

# Needs SocketCAN (vcan0) and gpio-sim: skips here, runs inside qemu (scripts/kernel-tests.sh).
svs_add_test(test_datalink_kernel SOURCES test_kernel.cpp LIBS svs::datalink LABELS "datalink;kernel")

# svs monitor end to end: loopback UDP (bash /dev/udp) and a candump log.
add_test(NAME Svs.MonitorShowsXPlaneStateFromLoopbackUdp
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/monitor_udp.sh $<TARGET_FILE:svs>)
add_test(NAME Svs.MonitorDecodesCanAerospaceCandumpLog
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/monitor_candump.sh $<TARGET_FILE:svs>)
set_tests_properties(Svs.MonitorShowsXPlaneStateFromLoopbackUdp Svs.MonitorDecodesCanAerospaceCandumpLog
  PROPERTIES LABELS "cli;datalink" PASS_REGULAR_EXPRESSION "monitor_(udp|candump): ok")
