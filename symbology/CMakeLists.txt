add_library(svs_symbology src/attitude.cpp)
add_library(svs::symbology ALIAS svs_symbology)
target_include_directories(svs_symbology PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE src)
target_link_libraries(svs_symbology PUBLIC svs::core PRIVATE svs_warnings)
