find_package(Threads REQUIRED)
pkg_check_modules(PCAP REQUIRED IMPORTED_TARGET libpcap)
pkg_check_modules(GPIOD REQUIRED IMPORTED_TARGET libgpiod)

add_library(svs_datalink
  src/protocol.cpp
  src/values.cpp
  src/state_store.cpp
  src/gdl90.cpp
  src/canaerospace.cpp
  src/canfix.cpp
  src/xplane.cpp
  src/flightgear.cpp
  src/flightgear_native.cpp
  src/weather.cpp
  src/fisb.cpp
  src/candump.cpp
  src/ingest.cpp
  src/transport.cpp
  src/snapshot_json.cpp
  src/pcap_writer.cpp
  src/discretes.cpp)
add_library(svs::datalink ALIAS svs_datalink)
target_include_directories(svs_datalink PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE src)
target_link_libraries(svs_datalink PUBLIC svs::core Threads::Threads PRIVATE svs_warnings PkgConfig::PCAP PkgConfig::GPIOD)
