# The built-in scenario (svs replay default) is sim/scenarios/default.toml,
# embedded at build as the shaders are.
set(svs_default_scenario_header ${CMAKE_CURRENT_BINARY_DIR}/generated/default_scenario.h)
add_custom_command(OUTPUT ${svs_default_scenario_header}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/scenarios/default.toml
          -DOUTPUT=${svs_default_scenario_header} -DNAME=kDefaultScenarioToml -P ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/default.toml ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding sim/scenarios/default.toml"
  VERBATIM)
add_library(svs_sim
  ${svs_default_scenario_header}
  src/scripted_flight.cpp
  src/scenario.cpp
  src/approach.cpp
  src/aircraft.cpp
  src/track.cpp
  src/weather_cells.cpp
  src/simulator.cpp
  src/xplane_rref_server.cpp)
add_library(svs::sim ALIAS svs_sim)
target_include_directories(svs_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE src ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(svs_sim PUBLIC svs::core svs::terrain svs::datalink glm::glm
  PRIVATE svs_warnings tomlplusplus::tomlplusplus)

# NEXRAD Level III and GRIB winds into our weather messages (svs weather).
# A library of its own so svs_sim needs neither eccodes nor bzip2.
# Debian's eccodes.pc names an include dir that does not exist: find the parts directly.
find_path(ECCODES_INCLUDE_DIR eccodes.h REQUIRED)
find_library(ECCODES_LIBRARY eccodes REQUIRED)
find_package(BZip2 REQUIRED)
add_library(svs_sim_weather src/nexrad_level3.cpp src/grib_winds.cpp src/weather_import.cpp)
add_library(svs::sim_weather ALIAS svs_sim_weather)
target_include_directories(svs_sim_weather PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE src)
target_include_directories(svs_sim_weather SYSTEM PRIVATE ${ECCODES_INCLUDE_DIR})
target_link_libraries(svs_sim_weather PUBLIC svs::core svs::datalink
  PRIVATE svs_warnings ${ECCODES_LIBRARY} BZip2::BZip2)
