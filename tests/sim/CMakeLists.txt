svs_add_test(test_sim SOURCES test_scripted_flight.cpp test_simulator.cpp test_xplane_rref_server.cpp LIBS svs::sim LABELS sim)
# svs sim answering X-Plane RREF for a real svs monitor and svs record, on loopback.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME Svs.SimAnswersRrefSubscriptionsOfMonitor
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/sim_rref.py $<TARGET_FILE:svs> monitor)
  add_test(NAME Svs.RecordSubscribesToXPlaneAddressByRref
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/sim_rref.py $<TARGET_FILE:svs> record)
  set_tests_properties(Svs.SimAnswersRrefSubscriptionsOfMonitor Svs.RecordSubscribesToXPlaneAddressByRref
    PROPERTIES LABELS "cli;sim" PASS_REGULAR_EXPRESSION "sim_rref (monitor|record): ok")
endif()
# NEXRAD Level III and GRIB winds into our weather messages (svs weather).
find_package(BZip2 REQUIRED)
svs_add_test(test_sim_weather SOURCES test_nexrad_level3.cpp test_weather_import.cpp
  LIBS svs::sim_weather BZip2::BZip2 LABELS sim)
# svs weather end to end on the real files (skipped, 77, without ../shared unless on CI).
set(svs_wx_data ${SVS_SHARED_DATA_DIR}/weather)
add_test(NAME Svs.WeatherTurnsNexradAndGribIntoOurMessages COMMAND sh -c
  "if [ ! -f \"$1\" ]; then [ \"$CI\" = true ] && exit 1; exit 77; fi; exec \"$0\" weather --nexrad \"$1\" --grib \"$2\" -o \"$3\""
  $<TARGET_FILE:svs> ${svs_wx_data}/KLOT_N0Q_20210815_0710.nids ${svs_wx_data}/gfs.t12z.pgrbf120.2p5deg.grib2
  ${CMAKE_CURRENT_BINARY_DIR}/klot.svwx)
set_tests_properties(Svs.WeatherTurnsNexradAndGribIntoOurMessages PROPERTIES LABELS "cli;sim" SKIP_RETURN_CODE 77
  PASS_REGULAR_EXPRESSION "KLOT 41.604N 88.085W product 94 2021-08-15 07:09:05Z.*grid 136x136x8 .*max 58.0 dBZ.*winds in 147968 of 147968 cells.*[1-9][0-9]* hazard cells >= 40 dBZ")
add_test(NAME Svs.WeatherNamesTheDecodeError COMMAND sh -c
  "if [ ! -f \"$1\" ]; then [ \"$CI\" = true ] && exit 1; exit 77; fi; exec \"$0\" weather --nexrad \"$1\" -o \"$2\""
  $<TARGET_FILE:svs> ${svs_wx_data}/gfs.t12z.pgrbf120.2p5deg.grib2 ${CMAKE_CURRENT_BINARY_DIR}/bad.svwx)
set_tests_properties(Svs.WeatherNamesTheDecodeError PROPERTIES LABELS "cli;sim" SKIP_RETURN_CODE 77
  PASS_REGULAR_EXPRESSION "svs: error: .*gfs.t12z.pgrbf120.2p5deg.grib2: level III: message code [0-9]+ .*\\[bad_message_header\\]")
