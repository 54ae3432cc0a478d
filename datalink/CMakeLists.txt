find_package(Threads REQUIRED)
pkg_check_modules(PCAP REQUIRED IMPORTED_TARGET libpcap)
pkg_check_modules(GPIOD REQUIRED IMPORTED_TARGET libgpiod)

# The World Magnetic Model's coefficients (datalink/data/wmm/WMM2025.COF, NOAA
# NCEI, public domain), embedded at build as the shaders are.
set(svs_wmm_header ${CMAKE_CURRENT_BINARY_DIR}/generated/wmm2025_cof.h)
add_custom_command(OUTPUT ${svs_wmm_header}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/data/wmm/WMM2025.COF
          -DOUTPUT=${svs_wmm_header} -DNAME=kWmm2025Cof -P ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/wmm/WMM2025.COF ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding datalink/data/wmm/WMM2025.COF"
  VERBATIM)

add_library(svs_datalink
  ${svs_wmm_header}
  src/magnetic_model.cpp
  src/protocol.cpp
  src/values.cpp
  src/state_store.cpp
  src/gdl90.cpp
  src/canaerospace.cpp
  src/canfix.cpp
  src/xplane.cpp
  src/xplane_rref.cpp
  src/flightgear.cpp
  src/flightgear_native.cpp
  src/weather.cpp
  src/fisb.cpp
  src/candump.cpp
  src/ingest.cpp
  src/transport.cpp
  src/snapshot_json.cpp
  src/pcap_writer.cpp
  src/pcap_reader.cpp
  src/discretes.cpp)
add_library(svs::datalink ALIAS svs_datalink)
target_include_directories(svs_datalink PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE src ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(svs_datalink PUBLIC svs::core Threads::Threads PRIVATE svs_warnings PkgConfig::PCAP PkgConfig::GPIOD)
