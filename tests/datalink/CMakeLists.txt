find_package(ZLIB REQUIRED)
svs_add_test(test_datalink
  SOURCES test_state_store.cpp test_magnetic_model.cpp test_gdl90.cpp test_can_codecs.cpp test_sim_codecs.cpp test_flightgear_native.cpp test_weather.cpp
          test_fisb.cpp test_candump.cpp test_ingest.cpp test_plausibility.cpp test_udp.cpp test_xplane_rref.cpp test_pcap.cpp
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

# sim/flightgear/svs.xml through a real XML parser (python3's expat; SimGear's
# property-list reader is expat too): FlightGear 2020.3 refused the file when a
# comment held "--". The chunk names and order are checked by
# FlightGear.ShippedProtocolFileDeclaresTheDecodedFieldsInOrder in test_datalink.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME FlightGear.ProtocolFileIsWellFormedXml
    COMMAND ${Python3_EXECUTABLE} -c
      "import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1]).getroot(); c = r.findall('generic/output/chunk'); assert r.tag == 'PropertyList' and len(c) == 15, (r.tag, len(c)); print('svs.xml ok:', len(c), 'chunks')"
      ${CMAKE_SOURCE_DIR}/sim/flightgear/svs.xml)
  set_tests_properties(FlightGear.ProtocolFileIsWellFormedXml PROPERTIES LABELS datalink PASS_REGULAR_EXPRESSION "svs.xml ok")
  # svs monitor subscribing by RREF to a stand-in for X-Plane with its own reading of the layout.
  add_test(NAME Svs.MonitorSubscribesToXPlaneByRref
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/monitor_rref.py $<TARGET_FILE:svs>)
  set_tests_properties(Svs.MonitorSubscribesToXPlaneByRref PROPERTIES LABELS "cli;datalink" PASS_REGULAR_EXPRESSION "monitor_rref: ok")
endif()

# Decodes a capture of real FlightGear datagrams for scripts/flightgear-e2e.sh
# (opt-in, SVS_FLIGHTGEAR=1); built only when asked for.
add_executable(flightgear_capture_decode EXCLUDE_FROM_ALL flightgear/capture_decode.cpp)
target_link_libraries(flightgear_capture_decode PRIVATE svs::datalink svs_warnings)
